// The paper's ordering claims (sec 7.2.1, 7.2.2, Figs 8 and 9) at dr = 0.01 m: the embankment area eroded
// 5.7 s after overtopping began grows with the discharge (11.31 < 15 < 20 L/s), is larger without yield
// stress (phi = 0, case 2) than with phi = 37 deg (case 1), and smaller with mu0 = 0.06 Pa s (case 3) than
// with 0.6 Pa s. The discharge variants are measured from their own overtopping; the rheology variants share
// case 1's inflow and filling, so they are measured at case 1's time: without yield stress (case 2) the
// embankment slumps under its own weight before the water arrives, and the water never passes over a crest
// at 0.15 m, the overtopping event of the scene (measured: crest 0.086 m at 2 s). The event is the overflow,
// the crest's discharge reaching a quarter of the inflow's, not the inflow bore's runup over the crest,
// which comes 2 s earlier at 15 and 20 L/s (docs/method.md, "The overtopping event"). Label "slow": five runs of
// 11 s simulated (about 17 minutes on two cores). Set SEDSPH_BREACH_RUNS=DIR to reuse runs made before
// (subdirectories named as the scenes below).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "run_case.hpp"
#include "summary.hpp"

namespace sedsph {
namespace {

/// The paper's second profile time after overtopping, s (paper 7.2, Fig 5).
constexpr double kTime = 5.7;
/// Long enough for the slowest-filling variant: the reservoir overflows at about 3.5 s at 11.31 L/s, + 5.7 s.
constexpr double kEnd = 11.0;

/// The embankment's footprint, m: upstream and downstream toes (cases/embankment_breach/scene.toml).
constexpr double kToe = 1.0, kHeel = 1.9;
/// Grid of the bed envelope, m: extract-profile's default dr / 2 at dr = 0.01 m.
constexpr double kDx = 0.005;

double initialBed(double x) {  // the trapezoid: toe 1.0 m, crest 1.4-1.5 m at 0.2 m, toe 1.9 m
  if (x <= kToe || x >= kHeel) return 0.0;
  if (x < 1.4) return 0.5 * (x - 1.0);
  if (x <= 1.5) return 0.2;
  return 0.5 * (1.9 - x);
}

/// Eroded area (m^2 per unit width) from extract-profile's bed envelope: the integral of (z0 - z)+ over
/// the footprint 1.0-1.9 m, where no bed (an empty cell, or an x beyond the curve's ends: a slumped bank
/// that spread downstream leaves no curve upstream) counts as z = 0.
double erodedArea(const std::string& run, const std::string& scratch, const std::string& timeOrigin) {
  const std::string csv = scratch + "/bed.csv";
  const std::string cmd = std::string(EXTRACT_PROFILE_EXE) + " '" + run +
                          "' --curve bed --phase sediment --time-origin " + timeOrigin + " --times " +
                          std::to_string(kTime) + " --dx " + std::to_string(kDx) + " --out '" + csv + "' > '" +
                          scratch + "/extract.log' 2>&1";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("extract-profile failed: " + test::readText(scratch + "/extract.log"));
  std::istringstream in(test::readText(csv));
  std::string line;
  std::map<long, double> bed;  // grid cell round(x / dx) -> z, present only where the curve is
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'x') continue;
    const auto comma = line.find(',');
    const std::string zs = line.substr(comma + 1);
    if (!zs.empty()) bed[std::lround(std::stod(line.substr(0, comma)) / kDx)] = std::stod(zs);
  }
  double area = 0.0;
  for (long k = std::lround(kToe / kDx); k < std::lround(kHeel / kDx); ++k) {
    const auto it = bed.find(k);
    const double z = it == bed.end() ? 0.0 : std::max(it->second, 0.0);
    area += std::max(initialBed((static_cast<double>(k) + 0.5) * kDx) - z, 0.0) * kDx;
  }
  return area;
}

/// The run directory of a scene at dr = 0.01 m to kEnd: reused from SEDSPH_BREACH_RUNS or run here.
std::string runScene(const std::string& scene) {
  const char* reuse = std::getenv("SEDSPH_BREACH_RUNS");
  if (reuse && std::filesystem::exists(std::string(reuse) + "/" + scene + "/summary.json"))
    return std::string(reuse) + "/" + scene;
  const std::string dir = test::scratchDir("breach_ordering_" + scene);
  const std::string run = dir + "/run";
  const std::string file = test::variant(dir, scene + ".toml", test::source("cases/embankment_breach/" + scene + ".toml"),
                                         "[resolution]\ndr = 0.01\n[time]\nend = " + std::to_string(kEnd) + "\n");
  const auto r = test::solve({file, "--out", run, "--quiet"});
  if (r.exitCode != 0) throw std::runtime_error(scene + ": " + r.output);
  return run;
}

/// The overtopping time of a run, s, from its summary.json.
double overtoppingTime(const std::string& run) {
  const auto v = test::summaryValue(test::readText(run + "/summary.json"), "events", "overtopping_start");
  if (!v) throw std::runtime_error(run + ": no overtopping_start event in summary.json");
  return std::stod(*v);
}

double measure(const std::string& run, const std::string& scene, const std::string& timeOrigin) {
  const double a = erodedArea(run, test::scratchDir("breach_ordering_extract_" + scene), timeOrigin);
  std::cout << scene << ": eroded area " << a << " m^2 at " << kTime << " s after " << timeOrigin << std::endl;
  return a;
}

TEST(BreachOrdering, DischargeAndRheologyOrderTheErosionAsThePaperSays) {
  // ctest sets passive OpenMP waiting for every test (tests/CMakeLists.txt); for these small runs of many
  // steps that costs 2.5 times the wall time (the dr = 0.01 m breach to 20 s: 1,288 s against 518 s), and this
  // test outlives the others, so its solver runs spin.
  setenv("OMP_WAIT_POLICY", "ACTIVE", 1);
  const std::string caseOneRun = runScene("scene");
  const double base = measure(caseOneRun, "scene", "overtopping_start");
  const double q15 = measure(runScene("q15"), "q15", "overtopping_start");
  const double q20 = measure(runScene("q20"), "q20", "overtopping_start");
  char caseOne[32];
  std::snprintf(caseOne, sizeof caseOne, "%.9g", overtoppingTime(caseOneRun));
  const double noYield = measure(runScene("rheology_case2"), "rheology_case2", caseOne);
  const double lowMu = measure(runScene("rheology_case3"), "rheology_case3", caseOne);
  // The embankment holds 0.1 m^2; something must have eroded for the ordering to mean anything.
  EXPECT_GT(base, 0.002);
  EXPECT_LT(base, q15);   // paper 7.2.1, Fig 8
  EXPECT_LT(q15, q20);
  EXPECT_GT(noYield, base);  // paper 7.2.2, Fig 9: phi = 0 breaches faster
  EXPECT_LT(lowMu, base);    // paper 7.2.2: reducing the consistency index reduces the eroded area
}

}  // namespace
}  // namespace sedsph
