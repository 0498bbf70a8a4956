// The paper's ordering claims (sec 7.2.1, 7.2.2, Figs 8 and 9) at dr = 0.01 m: the embankment area eroded
// 5.7 s after overtopping began grows with the discharge (11.31 < 15 < 20 L/s), is larger without yield
// stress (phi = 0, case 2) than with phi = 37 deg (case 1), and smaller with mu0 = 0.06 Pa s (case 3) than
// with 0.6 Pa s. Label "slow": five runs of 11 s simulated (about 40 minutes on two cores). Set
// SEDSPH_BREACH_RUNS=DIR to reuse runs made before (subdirectories named as the scenes below).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_case.hpp"

namespace sedsph {
namespace {

/// The paper's second profile time after overtopping, s (paper 7.2, Fig 5).
constexpr double kTime = 5.7;
/// Long enough for the slowest-filling variant: filling ~4.3 s (0.24 m^2 at q = 0.0566 m^2/s) + 5.7 s.
constexpr double kEnd = 11.0;

double initialBed(double x) {  // the trapezoid: toe 1.0 m, crest 1.4-1.5 m at 0.2 m, toe 1.9 m
  if (x <= 1.0 || x >= 1.9) return 0.0;
  if (x < 1.4) return 0.5 * (x - 1.0);
  if (x <= 1.5) return 0.2;
  return 0.5 * (1.9 - x);
}

/// Eroded area (m^2 per unit width) from extract-profile's bed envelope: sum of (z0 - z)+ dx over the
/// footprint, where an empty cell (no bed left) counts as z = 0.
double erodedArea(const std::string& run, const std::string& scratch) {
  const std::string csv = scratch + "/bed.csv";
  const std::string cmd = std::string(EXTRACT_PROFILE_EXE) + " '" + run +
                          "' --curve bed --phase sediment --time-origin overtopping_start --times " +
                          std::to_string(kTime) + " --out '" + csv + "' > '" + scratch + "/extract.log' 2>&1";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("extract-profile failed: " + test::readText(scratch + "/extract.log"));
  std::istringstream in(test::readText(csv));
  std::string line;
  std::vector<std::pair<double, double>> bed;  // (x, z), z < 0 when empty
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'x') continue;
    const auto comma = line.find(',');
    const double x = std::stod(line.substr(0, comma));
    const std::string zs = line.substr(comma + 1);
    bed.emplace_back(x, zs.empty() ? -1.0 : std::stod(zs));
  }
  double area = 0.0;
  for (std::size_t k = 0; k + 1 < bed.size(); ++k) {
    const double x = bed[k].first, dx = bed[k + 1].first - x;
    if (x < 1.0 || x >= 1.9) continue;
    area += std::max(initialBed(x) - std::max(bed[k].second, 0.0), 0.0) * dx;
  }
  return area;
}

double runAndMeasure(const std::string& scene) {
  const char* reuse = std::getenv("SEDSPH_BREACH_RUNS");
  const std::string dir = test::scratchDir("breach_ordering_" + scene);
  std::string run = dir + "/run";
  if (reuse && std::filesystem::exists(std::string(reuse) + "/" + scene + "/summary.json")) {
    run = std::string(reuse) + "/" + scene;
  } else {
    const std::string file = test::variant(dir, scene + ".toml", test::source("cases/embankment_breach/" + scene + ".toml"),
                                           "[resolution]\ndr = 0.01\n[time]\nend = " + std::to_string(kEnd) + "\n");
    const auto r = test::solve({file, "--out", run, "--quiet"});
    if (r.exitCode != 0) throw std::runtime_error(scene + ": " + r.output);
  }
  const double a = erodedArea(run, dir);
  std::cout << scene << ": eroded area " << a << " m^2 at " << kTime << " s after overtopping\n";
  return a;
}

TEST(BreachOrdering, DischargeAndRheologyOrderTheErosionAsThePaperSays) {
  const double base = runAndMeasure("scene");
  const double q15 = runAndMeasure("q15"), q20 = runAndMeasure("q20");
  const double noYield = runAndMeasure("rheology_case2"), lowMu = runAndMeasure("rheology_case3");
  // The embankment holds 0.1 m^2; something must have eroded for the ordering to mean anything.
  EXPECT_GT(base, 0.002);
  EXPECT_LT(base, q15);   // paper 7.2.1, Fig 8
  EXPECT_LT(q15, q20);
  EXPECT_GT(noYield, base);  // paper 7.2.2, Fig 9: phi = 0 breaches faster
  EXPECT_LT(lowMu, base);    // paper 7.2.2: reducing the consistency index reduces the eroded area
}

}  // namespace
}  // namespace sedsph
