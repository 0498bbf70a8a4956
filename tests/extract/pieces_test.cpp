// The parallel form of a frame (docs/output-format.md): a .pvtu and its pieces read as the whole VTU frame,
// by readFrame and by extract-profile; a piece that is missing, unreadable or of other types than the .pvtu
// declares is an error naming it, never a smaller or garbled frame.
#include <gtest/gtest.h>

#include <array>
#include <fstream>
#include <map>

#include "command.hpp"
#include "extract_error.hpp"
#include "synthetic.hpp"

namespace sedsph::extract::test {
namespace {

namespace fs = std::filesystem;

constexpr double kDr = 0.01;        // m
constexpr double kLength = 0.4;     // m
constexpr double kWaterTop = 0.15;  // m

/// A jittered sediment bed rising 0.1 m/s from 0.05 m, water above it and a floor: every phase and kind.
Frame bedFrame(double t) {
  const double bedTop = 0.05 + 0.1 * t;
  Frame f = emptyFrame(kDr, t);
  fillLattice(f, 0.0, kLength, 0.0, bedTop, kSediment, [](double, double) { return true; }, 0.2);
  fillColumns(f, 0.0, kLength, bedTop, kWater, [](double) { return kWaterTop; });
  addFloor(f, 0.0, kLength);
  return f;
}

/// The path in single quotes, for the shell.
std::string q(const fs::path& p) {
  std::string quoted = "'";
  quoted += p.string();
  quoted += "'";
  return quoted;
}

/// readFrame(file) throws an ExtractError whose message holds `expected`.
void expectReadError(const fs::path& file, const std::string& expected) {
  try {
    readFrame(file);
    ADD_FAILURE() << file << ": read without an error";
  } catch (const ExtractError& e) {
    EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what() << "\nlacks: " << expected;
  }
}

TEST(PvtuFrame, PiecesReadAsTheWholeFrame) {
  const auto dir = freshDirectory("pvtu-read");
  const Frame frame = bedFrame(0.25);
  writeFrame(frame, dir / "whole.vtu");
  const Frame whole = readFrame(dir / "whole.vtu");
  const std::size_t n = frame.size();
  ASSERT_EQ(whole.size(), n);
  for (const std::vector<std::size_t>& sizes : std::vector<std::vector<std::size_t>>{
           {n / 2, n - n / 2}, {n / 3, 0, n - n / 3}, {0, n / 4, n - n / 4}}) {
    const auto pvtu = dir / ("pieces" + std::to_string(sizes.size()) + "_" + std::to_string(sizes[0]) + ".pvtu");
    writePieces(frame, sizes, pvtu);
    SCOPED_TRACE(pvtu.string());
    const Frame pieces = readFrame(pvtu);
    EXPECT_EQ(pieces.file, pvtu);
    EXPECT_EQ(pieces.x, whole.x);
    EXPECT_EQ(pieces.z, whole.z);
    EXPECT_EQ(pieces.phase, whole.phase);
    EXPECT_EQ(pieces.kind, whole.kind);
    EXPECT_EQ(pieces.time, whole.time);
    EXPECT_EQ(pieces.dr, whole.dr);
    EXPECT_EQ(pieces.phaseNames, whole.phaseNames);
  }
}

/// The files extract-profile --curve bed writes for `run` into `out`, by name.
std::map<std::string, std::string> bedProfile(const fs::path& run, const fs::path& out) {
  const auto r = runCommand(EXTRACT_PROFILE_EXE, q(run) + " --curve bed --out " + q(out / "bed.csv"));
  EXPECT_EQ(r.exitCode, 0) << r.output;
  std::map<std::string, std::string> files;
  for (const auto& e : fs::directory_iterator(out)) files[e.path().filename().string()] = readText(e.path().string());
  return files;
}

TEST(PvtuFrame, ExtractProfileWritesTheSameCurvesFromPieces) {
  const auto run = freshDirectory("pvtu-profile") / "run";   // both forms at this path: the header names it
  const std::vector<Frame> frames = {bedFrame(0.0), bedFrame(0.1), bedFrame(0.2)};
  writeRun(run, frames);
  const auto fromVtu = bedProfile(run, run.parent_path() / "vtu");
  fs::remove_all(run);
  writeRun(run, frames, {}, {0.3, 0.0, 0.7});
  ASSERT_FALSE(fs::exists(run / "frames" / "frame_000000.vtu"));
  auto fromPvtu = bedProfile(run, run.parent_path() / "pvtu");
  ASSERT_EQ(fromPvtu.size(), 3 + frames.size());   // envelope, polylines, .pvd, one VTP per frame
  ASSERT_EQ(fromPvtu.size(), fromVtu.size());
  EXPECT_NE(fromPvtu["bed.csv"].find(": frame frame_000000.pvtu (run clock 0 s)"), std::string::npos);
  for (auto& [name, text] : fromPvtu) {   // byte for byte, once the header's frame files are named alike
    for (std::size_t at = text.find(".pvtu"); at != std::string::npos; at = text.find(".pvtu", at))
      text.replace(at, 5, ".vtu");
    EXPECT_TRUE(fromVtu.count(name) == 1 && text == fromVtu.at(name)) << name << " differs";
  }
}

TEST(PvtuFrame, AMissingPieceIsAnErrorNamingIt) {
  const auto run = freshDirectory("pvtu-missing") / "run";
  writeRun(run, {bedFrame(0.0), bedFrame(0.1)}, {}, {0.3, 0.0, 0.7});
  const auto out = run.parent_path() / "out" / "bed.csv";
  for (const char* name : {"frame_000001_2.vtu", "frame_000001_1.vtu"}) {   // 70 % of the particles; none
    const auto piece = run / "frames" / name;
    fs::rename(piece, piece.string() + ".away");
    const auto r = runCommand(EXTRACT_PROFILE_EXE, q(run) + " --curve bed --out " + q(out));
    EXPECT_EQ(r.exitCode, 2) << r.output;
    EXPECT_NE(r.output.find((run / "frames" / "frame_000001.pvtu").string() + ": piece " + piece.string() +
                            ": no such file"),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(out)) << "output written from a frame with a piece missing";
    fs::rename(piece.string() + ".away", piece);
  }
  EXPECT_EQ(runCommand(EXTRACT_PROFILE_EXE, q(run) + " --curve bed --out " + q(out)).exitCode, 0);
}

TEST(PvtuFrame, AnUnreadableOrMistypedPieceIsAnErrorNamingIt) {
  const auto dir = freshDirectory("pvtu-unreadable");
  const Frame frame = bedFrame(0.0);
  const std::size_t n = frame.size();
  const auto pvtu = dir / "frame.pvtu";
  auto pieces = writePieces(frame, {n / 2, n - n / 2}, pvtu);
  ASSERT_EQ(readFrame(pvtu).size(), n);
  const std::string bytes = readText(pieces[1].string());   // cut short, as by a rank killed mid-write
  std::ofstream(pieces[1], std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  expectReadError(pvtu, pvtu.string() + ": piece " + pieces[1].string() + ": not a readable VTU piece");

  // Types other than the pieces': VTK would copy their bytes as the declared type (a wider piece overruns).
  for (const auto& [from, to, message] : std::vector<std::array<std::string, 3>>{
           {"\"Float32\"", "\"Float64\"", "its points are float[3], the .pvtu declares double[3]"},
           {"\"Int32\" Name=\"kind\"", "\"Int8\" Name=\"kind\"",
            "its point array 'kind' is int[1], the .pvtu declares signed char[1]"}}) {
    pieces = writePieces(frame, {n / 2, n - n / 2}, pvtu);
    std::string text = readText(pvtu.string());
    text.replace(text.find(from), from.size(), to);
    std::ofstream(pvtu) << text;
    expectReadError(pvtu, pieces[0].string() + ": not a readable VTU piece (" + message + ")");
  }

  writePieces(frame, {}, pvtu);
  expectReadError(pvtu, pvtu.string() + ": lists no pieces");
}

}  // namespace
}  // namespace sedsph::extract::test
