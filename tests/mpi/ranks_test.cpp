// Runs on several MPI ranks give the frames of one rank, byte for byte (docs/parallel.md): the settled
// hydrostatic tank and the wet dam break with its gate (also shifted, with its pairing measure), on 2 and 3
// ranks (oversubscribed on this 2-core machine), with particles crossing the slabs' edges and the ghosts
// chosen again on the way; a periodic channel, its particles crossing the seam; runs killed on 2 ranks and
// resumed on 2 (the same bytes), on 3 and on one; an unstable run stopped on every rank with one diagnosis.
// Every effect of the registry runs in one of these scenes. Label mpi; skipped with a message in a build
// without MPI.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <string>

#include <vtkDataArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLPUnstructuredGridReader.h>
#include <vtkXMLUnstructuredGridReader.h>

#include <map>

#include "run_case.hpp"

namespace sedsph::test {
namespace {

std::map<long, std::vector<double>> particlesById(const std::string& file);

/// mpirun -np N sph-solve ARGS (stdout and stderr).
Result solveOnRanks(int ranks, const std::vector<std::string>& args) {
  std::string cmd = std::string(MPIEXEC_EXE) + " --oversubscribe" + (geteuid() == 0 ? " --allow-run-as-root" : "") +
                    " -np " + std::to_string(ranks) + " " + SPH_SOLVE_EXE;  // CI runs as root
  for (const auto& a : args) cmd += " '" + a + "'";
  return runCommand(cmd);
}

long logged(const std::string& log, const std::string& what) {
  std::smatch m;
  if (!std::regex_search(log, m, std::regex("(\\d+) " + what))) return -1;
  return std::stol(m[1]);
}

/// The scene on one rank, then on 2 and 3 (or `rankCounts`): every frame identical; `migrates`: particles
/// moved between the ranks at the sorts; `chosenAtLeast`: how often the ghosts were chosen (else the test
/// would not exercise what it claims).
void expectSameFramesOnRanks(const std::string& name, const std::string& scene, const std::string& end,
                             bool migrates, long chosenAtLeast, std::vector<std::string>* dirs = nullptr,
                             const std::vector<int>& rankCounts = {2, 3}) {
  if (!kMpiBuilt) GTEST_SKIP() << "this build has no MPI (install libopenmpi-dev and rebuild)";
  const std::string one = scratchDir(name + "_1");
  const Result r1 = solve({scene, "--out", one, "--overwrite", "--quiet", "--threads", "1", "--end", end});
  ASSERT_EQ(r1.exitCode, 0) << r1.output;
  const std::vector<std::string> frames = framesOf(one);
  ASSERT_GE(frames.size(), 3u);
  if (dirs) dirs->push_back(one);
  for (int ranks : rankCounts) {
    const std::string dir = scratchDir(name + "_" + std::to_string(ranks));
    if (dirs) dirs->push_back(dir);
    const Result r = solveOnRanks(ranks, {scene, "--out", dir, "--overwrite", "--quiet", "--threads", "1", "--end", end});
    ASSERT_EQ(r.exitCode, 0) << r.output;
    const std::vector<std::string> got = framesOf(dir);
    ASSERT_EQ(got.size(), frames.size()) << ranks << " ranks";
    for (std::size_t k = 0; k < frames.size(); ++k)
      EXPECT_TRUE(readText(frames[k]) == readText(got[k])) << ranks << " ranks: " << got[k] << " differs from " << frames[k];
    const std::string log = readText(dir + "/log.txt");
    if (migrates) {
      EXPECT_GT(logged(log, "particles moved between ranks"), 0) << log;
    }
    EXPECT_GE(logged(log, "times;"), chosenAtLeast) << log;
    EXPECT_GT(logged(log, "ghosts at the end"), 0) << log;
  }
}

TEST(Ranks, TheWetDamBreakWithItsGateGivesTheFramesOfOneRank) {
  // A sort every 10 steps: the slabs move with the flow, particles migrate, ghosts are chosen at every sort.
  expectSameFramesOnRanks("mpi_dam_break", source("cases/dam_break_wet/d38_gate_from_rest_coarse.toml"), "0.25",
                          true, 300);
}

TEST(Ranks, GhostsChosenAgainAsParticlesMoveGiveTheFramesOfOneRank) {
  // One sort only (step 0): the ghosts are chosen again only when a particle has moved by half the margin.
  const std::string dir = scratchDir("mpi_unsorted_scene");
  const std::string scene = variant(dir, "unsorted.toml", source("cases/dam_break_wet/d38_gate_from_rest_coarse.toml"),
                                    "[time]\nsort_interval = 1000000\n");
  expectSameFramesOnRanks("mpi_unsorted", scene, "0.2", false, 4);
}

/// What the effects recorded with the frames: summary.json's "frame_values" ("" if absent).
std::string frameValues(const std::string& summary) {
  const std::size_t from = summary.find("\"frame_values\"");
  return from == std::string::npos ? std::string() : summary.substr(from, summary.find(']', from) - from);
}

TEST(Ranks, TheShiftedWetDamBreakAndItsPairingGiveTheResultsOfOneRank) {
  // Particle shifting reads its neighbours after the step (the ghosts take their owners' state after it
  // first); the pairing diagnostic searches every rank's fluid particles in one rank's order.
  const std::string dir = scratchDir("mpi_shifted_scene");
  const std::string scene = variant(dir, "shifted.toml", source("cases/dam_break_wet/d38_gate_from_rest_coarse.toml"),
                                    "[effects.particle_shifting]\nphases = [\"water\"]\n");
  std::vector<std::string> dirs;
  expectSameFramesOnRanks("mpi_shifted", scene, "0.15", true, 100, &dirs);
  if (dirs.size() != 3u) return;  // skipped, or failed above
  const std::string one = readText(dirs[0] + "/summary.json");
  ASSERT_NE(frameValues(one).find("paired_share"), std::string::npos) << one;
  for (std::size_t k = 1; k < dirs.size(); ++k)
    EXPECT_EQ(frameValues(readText(dirs[k] + "/summary.json")), frameValues(one)) << dirs[k];
}

TEST(Ranks, TheSettledHydrostaticTankGivesTheFramesOfOneRank) {
  // At rest the particles hardly move: migrations come from the settling of the first steps, if any; the
  // check of the frames is the point here, with the settling phase (to 0.3 s) damping owned particles and
  // ghosts alike, and after it.
  expectSameFramesOnRanks("mpi_tank", source("cases/hydrostatic_tank/settled.toml"), "0.35", false, 1, nullptr, {3});
}

TEST(Ranks, APeriodicChannelGivesTheFramesOfOneRankAsParticlesCrossTheSeam) {
  // The Bingham channel lengthened to 0.2 m (100 columns): the slabs close into a ring, the first and last
  // ranks are neighbours across the seam, and in 0.12 s the plug carries some 30 particles across it
  // (they migrate from the last rank to the first). The artificial viscosity is added so that every effect
  // of the registry runs in a test on ranks.
  const std::string dir = scratchDir("mpi_periodic_scene");
  const std::string scene = variant(dir, "long.toml", source("cases/bingham_poiseuille/scene.toml"),
                                    "[domain]\nperiodic_x = [0.0, 0.2]\n"
                                    "[fill.mud]\nphase = \"mud\"\nbox = { min = [0.0, 0.0], max = [0.2, 0.04] }\n"
                                    "[wall.floor]\npolyline = [[0.0, 0.0], [0.2, 0.0]]\nfluid_side = \"left\"\n"
                                    "[wall.ceiling]\npolyline = [[0.2, 0.04], [0.0, 0.04]]\nfluid_side = \"left\"\n"
                                    "[effects.artificial_viscosity]\nalpha = 0.01\n[time]\noutput_interval = 0.02\n");
  std::vector<std::string> dirs;
  expectSameFramesOnRanks("mpi_periodic", scene, "0.12", true, 100, &dirs);
  if (dirs.size() != 3u) return;
  // The test claims particles crossed the seam: ids near x = 0.2 m at the start are near x = 0 at the end.
  const auto frames = framesOf(dirs[0]);
  const auto first = particlesById(frames.front()), last = particlesById(frames.back());
  int crossed = 0;
  for (const auto& [id, v] : first) {
    const auto at = last.find(id);
    crossed += at != last.end() && v[0] > 0.19 && at->second[0] < 0.01 ? 1 : 0;
  }
  EXPECT_GE(crossed, 10) << "particles that crossed the seam";
}

TEST(Ranks, AChannelShorterThanTheGhostsReachRunsOnTwoAndOnSixRanks) {
  // The Bingham channel itself, 0.02 m long: the ghosts' reach (about 20 columns each side) exceeds the
  // period, so each rank holds every other particle once as a ghost, its nearest image in every pair. On 6
  // ranks its 7 sort columns leave a slab empty at some sorts and not at others: a rank owns nothing, joins
  // every exchange, and owns particles again (before, it skipped the sediment's exchanges and hung, and
  // then took the ghosts it received for its own).
  expectSameFramesOnRanks("mpi_short", source("cases/bingham_poiseuille/scene.toml"), "0.1", true, 1, nullptr, {2, 6});
}

/// The value of "key": in summary.json's text ("" if absent).
std::string summaryValue(const std::string& summary, const std::string& key) {
  std::smatch m;
  return std::regex_search(summary, m, std::regex("\"" + key + "\": ([-0-9.e+]+)")) ? m[1].str() : "";
}

TEST(Ranks, TheBreachWithItsInflowOutflowAndSedimentGivesTheFramesOfOneRank) {
  // The coarse breach with its outlet moved to x = 1.3 m, into the embankment: at the first step every
  // grain downstream of it leaves, the cut face then yields and slides out particle by particle, while the
  // inflow adds columns with the ids the outflow freed. Sediment columns and support chains cross the
  // slabs' edges (the embankment holds most of the particles, so the edges cut it).
  if (!kMpiBuilt) GTEST_SKIP() << "this build has no MPI";
  const std::string dir = scratchDir("mpi_breach_scene");
  const std::string scene = variant(dir, "cut.toml", source("cases/embankment_breach/dr0.01.toml"),
                                    "[effects.outflow]\nx = 1.3\n[time]\noutput_interval = 0.05\n");
  std::vector<std::string> dirs;
  expectSameFramesOnRanks("mpi_breach", scene, "0.3", true, 30, &dirs);
  ASSERT_EQ(dirs.size(), 3u);
  // The sums over the ranks, in the order of one rank: the masses in and out, and per frame the detached
  // grains and the sediment budget.
  const std::string one = readText(dirs[0] + "/summary.json");
  ASSERT_NE(frameValues(one).find("detached_grains"), std::string::npos) << one;
  for (std::size_t k = 1; k < dirs.size(); ++k) {
    const std::string got = readText(dirs[k] + "/summary.json");
    EXPECT_EQ(frameValues(got), frameValues(one)) << dirs[k];
    for (const std::string key : {"inflow_mass_in_kg_per_m", "outflow_mass_out_sediment_kg_per_m",
                                  "outflow_mass_out_water_kg_per_m"}) {
      ASSERT_FALSE(summaryValue(one, key).empty()) << key << " in\n" << one;
      EXPECT_EQ(summaryValue(got, key), summaryValue(one, key)) << key << " in " << dirs[k];
    }
  }
  EXPECT_GT(std::stod(summaryValue(one, "outflow_mass_out_sediment_kg_per_m")), 0.0) << "the cut removes sand";
  EXPECT_GT(std::stod(summaryValue(one, "inflow_mass_in_kg_per_m")), 0.0) << "the inflow runs";
}

std::string failedStep(const std::string& text) {
  std::smatch m;
  return std::regex_search(text, m, std::regex("unstable at step (\\d+)")) ? m[1].str() : "";
}

TEST(Ranks, AnUnstableRunStopsEveryRankWithOneDiagnosisNamingTheRank) {
  // tests/cases/watchdog_test.cpp's scene: c0 = 1 m/s for a 2 m column, the density leaves its bound.
  if (!kMpiBuilt) GTEST_SKIP() << "this build has no MPI";
  const std::string dir = scratchDir("mpi_watchdog");
  const std::string scene = variant(dir, "bad_c0.toml", source("cases/dam_break_dry/scene.toml"),
                                    "[resolution]\ndr = 0.05\n[eos]\nc0 = 1.0\n[time]\nend = 2.0\noutput_interval = 0.05\n");
  const Result one = solve({scene, "--out", dir + "/one", "--threads", "1", "--quiet"});
  ASSERT_EQ(one.exitCode, 3) << one.output;
  const Result two = solveOnRanks(2, {scene, "--out", dir + "/two", "--threads", "1", "--quiet"});
  ASSERT_EQ(two.exitCode, 3) << two.output;
  const std::string diagnosis = readText(dir + "/two/failure/diagnosis.txt");
  EXPECT_NE(diagnosis.find("density outside the phase's bound"), std::string::npos) << diagnosis;
  EXPECT_NE(diagnosis.find(" of 2: "), std::string::npos) << "the diagnosis names the rank:\n" << diagnosis;
  // The replay of the step's first evaluation, over the ranks, finds what it finds on one rank; the
  // offenders are written.
  const auto replay = [](const std::string& text) {
    const std::size_t at = text.find("replaying the step's first evaluation");
    return at == std::string::npos ? std::string() : text.substr(at, text.find('\n', at) - at);
  };
  const std::string alone = readText(dir + "/one/failure/diagnosis.txt");
  ASSERT_FALSE(replay(alone).empty()) << alone;
  EXPECT_EQ(replay(diagnosis), replay(alone)) << diagnosis;
  EXPECT_FALSE(particlesById(dir + "/two/failure/offenders.vtu").empty()) << diagnosis;
  EXPECT_EQ(failedStep(diagnosis), failedStep(readText(dir + "/one/failure/diagnosis.txt")))
      << "the same step fails on one rank and on two";
  EXPECT_NE(readText(dir + "/two/summary.json").find("\"status\": \"failed\""), std::string::npos);
  const auto a = framesOf(dir + "/one"), b = framesOf(dir + "/two");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_TRUE(readText(a[k]) == readText(b[k])) << b[k];
}

/// Starts `mpirun -np N sph-solve ARGS` in a process group of its own; returns the group's id.
pid_t startOnRanks(int ranks, const std::vector<std::string>& args) {
  std::string cmd = std::string("exec ") + MPIEXEC_EXE + " --oversubscribe" + (geteuid() == 0 ? " --allow-run-as-root" : "") +
                    " -np " + std::to_string(ranks) + " " + SPH_SOLVE_EXE;
  for (const auto& a : args) cmd += " '" + a + "'";
  cmd += " > /dev/null 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    setsid();
    execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

/// Runs the scene to 0.2 s on 2 ranks into `dir` and kills every rank (SIGKILL) once its sixth frame (of the
/// extension given) is written, before the twentieth.
::testing::AssertionResult killedOnTwoRanks(const std::string& scene, const std::string& dir, const std::string& ext) {
  const pid_t group = startOnRanks(2, {scene, "--out", dir, "--quiet", "--threads", "1", "--end", "0.2"});
  if (group <= 0) return ::testing::AssertionFailure() << "mpirun did not start";
  bool some = false;
  for (int waited = 0; waited < 1200 && !some; ++waited) {
    usleep(100000);
    some = std::ifstream(dir + "/frames/frame_000006" + ext).good();
  }
  kill(-group, SIGKILL);
  waitpid(group, nullptr, 0);
  if (!some) return ::testing::AssertionFailure() << "no sixth frame within 120 s";
  if (std::ifstream(dir + "/frames/frame_000020" + ext).good())
    return ::testing::AssertionFailure() << "the run ended before it was killed";
  return ::testing::AssertionSuccess();
}

TEST(Ranks, ARunKilledOnTwoRanksResumesOnThreeWithTheFramesOfOneUninterrupted) {
  if (!kMpiBuilt) GTEST_SKIP() << "this build has no MPI";
  const std::string scene = source("cases/dam_break_wet/d38_gate_from_rest_coarse.toml");
  const std::string one = scratchDir("mpi_restart_1"), dir = scratchDir("mpi_restart_n") + "/run";
  ASSERT_EQ(solve({scene, "--out", one, "--overwrite", "--quiet", "--threads", "1", "--end", "0.2"}).exitCode, 0);
  // Killed (SIGKILL, every rank) once it has written some frames; frames and checkpoints are written whole.
  ASSERT_TRUE(killedOnTwoRanks(scene, dir, ".vtu"));
  const Result r = solveOnRanks(3, {scene, "--restart", dir, "--quiet", "--threads", "1", "--end", "0.2"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  EXPECT_NE(readText(dir + "/log.txt").find("on 3 MPI ranks"), std::string::npos);
  const auto a = framesOf(one), b = framesOf(dir);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) EXPECT_TRUE(readText(a[k]) == readText(b[k])) << b[k] << " differs from " << a[k];
}

/// Every particle of a frame (a .vtu, or a .pvtu with its pieces) by id: its position and every point array.
std::map<long, std::vector<double>> particlesById(const std::string& file) {
  vtkSmartPointer<vtkUnstructuredGrid> grid;
  if (file.size() > 5 && file.substr(file.size() - 5) == ".pvtu") {
    vtkNew<vtkXMLPUnstructuredGridReader> r;
    r->SetFileName(file.c_str());
    r->Update();
    grid = r->GetOutput();
  } else {
    vtkNew<vtkXMLUnstructuredGridReader> r;
    r->SetFileName(file.c_str());
    r->Update();
    grid = r->GetOutput();
  }
  std::map<long, std::vector<double>> out;
  vtkPointData* pd = grid->GetPointData();
  vtkDataArray* id = pd->GetArray("id");
  if (id == nullptr) return out;
  for (vtkIdType k = 0; k < grid->GetNumberOfPoints(); ++k) {
    double p[3];
    grid->GetPoint(k, p);
    std::vector<double> v{p[0], p[2]};
    for (int a = 0; a < pd->GetNumberOfArrays(); ++a)
      for (int c = 0; c < pd->GetArray(a)->GetNumberOfComponents(); ++c) v.push_back(pd->GetArray(a)->GetComponent(k, c));
    out[static_cast<long>(id->GetTuple1(k))] = v;
  }
  return out;
}

/// The bytes of every file in dir/frames and of dir/particles.pvd, by name.
std::map<std::string, std::string> frameFiles(const std::string& dir) {
  std::map<std::string, std::string> out{{"particles.pvd", readText(dir + "/particles.pvd")}};
  for (const auto& e : std::filesystem::directory_iterator(dir + "/frames"))
    out[e.path().filename().string()] = readText(e.path().string());
  return out;
}

TEST(Ranks, FramesAndCheckpointsInPiecesResumeWithTheirBytesOnTheSameRankCountAndRedistributeOnAnother) {
  // gather_below = 0: every frame a .pvtu with one piece per rank, every checkpoint a manifest and one part
  // per rank. Killed on 2 ranks and resumed on 2: every piece, .pvtu and the .pvd are the bytes of an
  // uninterrupted run on 2 ranks. Then continued on 3 ranks from the parts of 2, and on one from the parts
  // of 3: each frame holds the particles of one uninterrupted rank, every value the same (pieces are in id
  // order within a rank, so the bytes of the pieces differ from those of a whole frame).
  if (!kMpiBuilt) GTEST_SKIP() << "this build has no MPI";
  const std::string scenes = scratchDir("mpi_pieces_scene");
  const std::string scene = variant(scenes, "pieces.toml", source("cases/dam_break_wet/d38_gate_from_rest_coarse.toml"),
                                    "[output]\ngather_below = 0\n");
  const std::string one = scratchDir("mpi_pieces_1"), two = scratchDir("mpi_pieces_2");
  const std::string dir = scratchDir("mpi_pieces_n") + "/run";
  ASSERT_EQ(solve({scene, "--out", one, "--overwrite", "--quiet", "--threads", "1", "--end", "0.25"}).exitCode, 0);
  const Result whole = solveOnRanks(2, {scene, "--out", two, "--overwrite", "--quiet", "--threads", "1", "--end", "0.2"});
  ASSERT_EQ(whole.exitCode, 0) << whole.output;
  ASSERT_TRUE(killedOnTwoRanks(scene, dir, ".pvtu"));
  const Result same = solveOnRanks(2, {scene, "--restart", dir, "--quiet", "--threads", "1", "--end", "0.2"});
  ASSERT_EQ(same.exitCode, 0) << same.output;
  const auto want = frameFiles(two), got = frameFiles(dir);
  EXPECT_EQ(got.size(), want.size());
  for (const auto& [name, bytes] : want) {
    const auto at = got.find(name);
    EXPECT_TRUE(at != got.end() && at->second == bytes) << name << " of the resumed run differs from " << two;
  }
  const Result r = solveOnRanks(3, {scene, "--restart", dir, "--quiet", "--threads", "1", "--end", "0.25"});
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string log = readText(dir + "/log.txt");
  EXPECT_NE(log.find("(in the parts of 2 ranks)"), std::string::npos) << log;
  EXPECT_NE(log.find("on 3 MPI ranks: the particles redistributed"), std::string::npos) << log;
  EXPECT_TRUE(std::ifstream(dir + "/frames/frame_000025_r2.vtu").good()) << "3 pieces after the restart";
  const auto a = framesOf(one), b = framesOf(dir);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(b[k].substr(b[k].size() - 5), ".pvtu") << b[k];
    const auto mine = particlesById(a[k]), theirs = particlesById(b[k]);
    ASSERT_FALSE(mine.empty()) << a[k];
    EXPECT_TRUE(theirs == mine) << b[k] << " holds other particles or values than " << a[k];
  }
  // One rank resumes from parts too: the newest checkpoint is a manifest.
  const Result single = solve({scene, "--restart", dir, "--quiet", "--threads", "1", "--end", "0.27"});
  ASSERT_EQ(single.exitCode, 0) << single.output;
  EXPECT_NE(readText(dir + "/log.txt").find("(in the parts of 3 ranks)"), std::string::npos);
}

TEST(Ranks, AFullDiskStopsEveryRankWithExit4NamingTheRankAndListsOnlyWholeFrames) {
  // Each rank under a file-size limit (RLIMIT_FSIZE, ulimit -f counts 512-byte blocks; SIGXFSZ ignored so that
  // write(2) fails with EFBIG as on a full disk): 200 kB, above a frame's piece (about 40 kB at dr = 4 mm),
  // below a checkpoint's part (about 450 kB). The first frame's pieces and .pvtu are written, its checkpoint
  // is not: every rank stops with exit 4, the summary names the rank and the file.
  if (!kMpiBuilt) GTEST_SKIP() << "this build has no MPI";
  const std::string scenes = scratchDir("mpi_full_scene"), dir = scratchDir("mpi_full") + "/run";
  const std::string scene = variant(scenes, "pieces.toml", source("cases/dam_break_wet/d38_gate_from_rest_coarse.toml"),
                                    "[output]\ngather_below = 0\n");
  const std::string cmd = std::string(MPIEXEC_EXE) + " --oversubscribe" + (geteuid() == 0 ? " --allow-run-as-root" : "") +
                          " -np 2 sh -c \"trap '' XFSZ; ulimit -f 400; exec '" + SPH_SOLVE_EXE + "' '" + scene +
                          "' --out '" + dir + "' --quiet --threads 1 --end 0.05\"";
  const Result r = runCommand(cmd);
  EXPECT_EQ(r.exitCode, 4) << r.output;
  const std::string summary = readText(dir + "/summary.json");
  EXPECT_NE(summary.find("\"status\": \"failed\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("rank "), std::string::npos) << "the failure names the rank:\n" << summary;
  EXPECT_NE(summary.find(".part.tmp: File too large"), std::string::npos) << summary;
  const auto frames = framesOf(dir);
  ASSERT_GE(frames.size(), 1u) << "the first frame's pieces fit under the limit";
  for (const auto& f : frames) EXPECT_FALSE(particlesById(f).empty()) << f << " is listed but not whole";
  for (const char* sub : {"/frames", "/checkpoint"})
    for (const auto& e : std::filesystem::directory_iterator(dir + sub))
      EXPECT_NE(e.path().extension(), ".tmp") << e.path() << " left behind";
}

}  // namespace
}  // namespace sedsph::test
