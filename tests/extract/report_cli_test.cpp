// extract-report end to end: the Table 1 layout from small synthetic runs, against an experiment and
// against the finest run, the observed order, costs, and the refusal of incomplete runs.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "command.hpp"
#include "measurement.hpp"
#include "report.hpp"
#include "synthetic.hpp"
#include "text.hpp"

namespace sedsph::extract::test {
namespace {

// Sine bed (mean 0.1 m, amplitude 0.02 m, wavelength 0.25 m, largest slope 1:2) over 0.5 m. Each run's bed
// stands kBiasDr * dr above it: an error proportional to dr, so the observed order must be 1.
constexpr double kMean = 0.1, kAmplitude = 0.02, kWavelength = 0.25, kLength = 0.5;   // m
constexpr double kBiasDr = 1.0;            // dimensionless
constexpr double kHref = 0.2;              // m, reference height written in the experiment files
const double kRunDr[] = {0.005, 0.02, 0.01};   // m, deliberately not sorted
const double kTimes[] = {0.1, 0.2};            // s
/// Extraction bias on a boundary-conforming bed of slope <= 1:2: (1/cos(theta) - 1)/2 dr = 0.06 dr
/// (the vertical effect of a normal dr/2 offset), so L1 = (1 +- 0.06) dr and |p - 1| <= log2(1.06/0.94)
/// = 0.17. Dimensionless.
constexpr double kBiasBoundDr = 0.06;
const double kOrderTolerance = std::log2((1.0 + kBiasBoundDr) / (1.0 - kBiasBoundDr));

double truth(double x) { return kMean + kAmplitude * std::sin(2.0 * M_PI * x / kWavelength); }

std::filesystem::path makeRun(const std::filesystem::path& root, double dr, const std::string& status = "complete",
                              const std::string& name = "", int ranks = 0) {
  std::vector<Frame> frames;
  for (const double t : kTimes) {
    Frame f = emptyFrame(dr, t);
    fillColumns(f, 0.0, kLength, 0.0, kSediment, [&](double x) { return truth(x) + kBiasDr * dr; });
    addFloor(f, 0.0, kLength);
    frames.push_back(f);
  }
  SummaryFields s;
  s.status = status;
  s.steps = static_cast<long>(1.0 / dr);
  s.wallSeconds = 0.01 / dr;
  s.ranks = ranks;
  const auto dir = root / (name.empty() ? "dr" + formatNumber(dr) : name);
  writeRun(dir, frames, s);
  return dir;
}

std::filesystem::path makeExperiment(const std::filesystem::path& root) {
  const auto dir = root / "experiment";
  std::filesystem::create_directories(dir);
  for (const double t : kTimes) {
    std::ofstream out(dir / ("bed_t" + formatNumber(t) + ".csv"));
    out << kExperimentMagic << "\n# source: synthetic sine bed\n# curve: bed\n# time_s: " << t
        << "\n# time_origin: 0\n# units: m\n# reference_height_m: " << kHref << "\n# reference_height_note: test\nx,z\n";
    for (int i = 0; i <= 500; ++i) out << formatFixed(i * 0.001, 6) << "," << formatFixed(truth(i * 0.001), 9) << "\n";
  }
  return dir;
}

struct Fixture {
  std::filesystem::path root, experiment;
  std::vector<std::filesystem::path> runs;
  std::string runArgs() const {
    std::string a = "--runs";
    for (const auto& r : runs) a += " '" + r.string() + "'";
    return a;
  }
};

Fixture makeFixture(const std::string& name) {
  Fixture f;
  f.root = freshDirectory(name);
  for (const double dr : kRunDr) f.runs.push_back(makeRun(f.root, dr));
  f.experiment = makeExperiment(f.root);
  return f;
}

TEST(ReportCli, Table1LayoutAgainstTheExperiment) {
  const Fixture fx = makeFixture("report-experiment");
  const auto out = fx.root / "report";
  const auto r = runCommand(EXTRACT_REPORT_EXE, fx.runArgs() + " --experiment '" + fx.experiment.string() + "' --out '" + out.string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string md = readText((out / "table.md").string());
  EXPECT_NE(md.find("| time (s) | dr = 0.02 m | dr = 0.01 m | dr = 0.005 m | p (0.02 / 0.01) | p (0.01 / 0.005) |"),
            std::string::npos) << md;
  EXPECT_NE(md.find("vs experiment: synthetic sine bed"), std::string::npos);
  EXPECT_NE(md.find("H_ref = 0.2 m (test)"), std::string::npos);
  EXPECT_NE(md.find("| cost: steps | 50 | 100 | 200 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| cost: threads | 1 | 1 | 1 |"), std::string::npos);
  EXPECT_EQ(md.find("cost: ranks"), std::string::npos) << "no run had several MPI ranks:\n" << md;
  for (const auto* file : {"table.csv", "table.tex", "norms.csv"}) EXPECT_TRUE(std::filesystem::exists(out / file));
  EXPECT_NE(readText((out / "table.tex").string()).find("\\multicolumn{3}{c}{approximate average error (\\%)}"),
            std::string::npos);

  // The same table in-process: every cell is L1 = (1 +- bias) dr, the order 1, and the file shows it.
  ReportOptions o;
  o.runs = fx.runs;
  o.experiment = {fx.experiment};
  const ErrorTable t = buildReport(o);
  ASSERT_EQ(t.times.size(), 2u);
  ASSERT_EQ(t.runs.size(), 3u);
  for (std::size_t i = 0; i < t.times.size(); ++i) {
    std::string expectedRow = "| " + formatNumber(t.times[i]);
    for (std::size_t k = 0; k < t.runs.size(); ++k) {
      const Norms& n = t.cells[i][k];
      EXPECT_NEAR(n.l1, kBiasDr * t.runs[k].dr, kBiasBoundDr * t.runs[k].dr) << "run " << t.runs[k].path;
      EXPECT_NEAR(n.percent, 100.0 * n.l1 / kHref, 1e-9);
      expectedRow += " | " + formatFixed(n.percent, 2);
    }
    for (std::size_t k = 0; k + 1 < t.runs.size(); ++k) {
      const double p = observedOrder(t.cells[i][k].percent, t.cells[i][k + 1].percent, t.runs[k].dr, t.runs[k + 1].dr);
      EXPECT_NEAR(p, 1.0, kOrderTolerance);
      expectedRow += " | " + formatFixed(p, 2);
    }
    EXPECT_NE(md.find(expectedRow + " |"), std::string::npos) << expectedRow << "\n" << md;
  }
}

TEST(ReportCli, ARunOnSeveralRanksShowsItsRanksBesideItsThreads) {
  // The finest run on 4 ranks, the middle one on one (its summary says so), the coarse one's summary
  // older than the field (one rank).
  Fixture fx;
  fx.root = freshDirectory("report-ranks");
  fx.runs = {makeRun(fx.root, 0.02), makeRun(fx.root, 0.01, "complete", "", 1), makeRun(fx.root, 0.005, "complete", "", 4)};
  fx.experiment = makeExperiment(fx.root);
  const auto out = fx.root / "report";
  const auto r = runCommand(EXTRACT_REPORT_EXE, fx.runArgs() + " --experiment '" + fx.experiment.string() + "' --out '" +
                                                    out.string() + "' --format md");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string md = readText((out / "table.md").string());
  EXPECT_NE(md.find("| cost: threads | 1 | 1 | 1 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| cost: ranks | 1 | 1 | 4 |"), std::string::npos) << md;
}

TEST(ReportCli, WithoutExperimentTheFinestRunIsTheLabelledReference) {
  const Fixture fx = makeFixture("report-reference");
  const auto out = fx.root / "report";
  const auto r = runCommand(EXTRACT_REPORT_EXE, fx.runArgs() + " --curve bed --reference-height 0.2 --times 0.1,0.2 --format md --out '" + out.string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string md = readText((out / "table.md").string());
  EXPECT_NE(md.find("vs reference run dr = 0.005 m"), std::string::npos) << md;
  EXPECT_NE(md.find("not an experiment"), std::string::npos);
  EXPECT_EQ(md.find("vs experiment"), std::string::npos);
  EXPECT_NE(md.find("| time (s) | dr = 0.02 m | dr = 0.01 m | p (0.02 / 0.01) |"), std::string::npos) << md;
  EXPECT_FALSE(std::filesystem::exists(out / "table.tex"));   // only the requested format
  const auto missing = runCommand(EXTRACT_REPORT_EXE, fx.runArgs() + " --curve bed --out '" + out.string() + "'");
  EXPECT_NE(missing.exitCode, 0);
  EXPECT_NE(missing.output.find("--reference-height"), std::string::npos) << missing.output;
}

TEST(ReportCli, RunsOfOneDrAreLabelledByTheirDirectoriesAndHaveNoOrder) {
  // A study of scene choices: every run at one dr against the last (the default, the reference, not a
  // column). Columns named by dr alone would be indistinguishable, and an order between equal dr is not
  // defined.
  const auto root = freshDirectory("report-one-dr");
  const auto a = makeRun(root, 0.01, "complete", "cfl0.35"), b = makeRun(root, 0.01, "complete", "full_reservoir");
  const auto ref = makeRun(root, 0.01, "complete", "default");
  const auto out = root / "report";
  const auto r = runCommand(EXTRACT_REPORT_EXE, "--runs '" + a.string() + "' '" + b.string() + "' '" + ref.string() +
                                                    "' --curve bed --reference-height 0.2 --times 0.1 --out '" + out.string() + "'");
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const std::string md = readText((out / "table.md").string());
  EXPECT_NE(md.find("| time (s) | dr = 0.01 m (cfl0.35) | dr = 0.01 m (full_reservoir) |\n|---:|---:|---:|"), std::string::npos) << md;
  EXPECT_EQ(md.find("| p ("), std::string::npos) << md;
  EXPECT_NE(md.find("| cost: steps | 100 | 100 |\n"), std::string::npos) << md;
  EXPECT_NE(readText((out / "table.tex").string()).find("\\begin{tabular}{lcc}"), std::string::npos);
}

TEST(ReportCli, IncompleteRunsAreRefusedUnlessAllowed) {
  Fixture fx = makeFixture("report-incomplete");
  fx.runs.push_back(makeRun(fx.root / "running", 0.0025, "running"));
  const auto out = fx.root / "report";
  const std::string args = fx.runArgs() + " --experiment '" + fx.experiment.string() + "' --out '" + out.string() + "'";
  const auto refused = runCommand(EXTRACT_REPORT_EXE, args);
  EXPECT_NE(refused.exitCode, 0);
  EXPECT_NE(refused.output.find("status is 'running'"), std::string::npos) << refused.output;
  EXPECT_NE(refused.output.find("--allow-incomplete"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(out / "table.md"));
  EXPECT_EQ(runCommand(EXTRACT_REPORT_EXE, args + " --allow-incomplete").exitCode, 0);
}

}  // namespace
}  // namespace sedsph::extract::test
