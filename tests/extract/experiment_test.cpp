// The sedsph experiment CSV, the WebPlotDigitizer import (command line and sidecar), and the shipped
// cases/dam_break_wet/experiment files checked against their originals.
#include <gtest/gtest.h>

#include <fstream>

#include "extract_error.hpp"
#include "measurement.hpp"
#include "synthetic.hpp"
#include "text.hpp"

namespace sedsph::extract::test {
namespace {

/// Round-off of a decimal string parsed as a double, relative. Dimensionless.
constexpr double kParse = 1e-12;
const std::filesystem::path kExperimentDir = std::filesystem::path(SEDSPH_SOURCE_DIR) / "cases/dam_break_wet/experiment";

void write(const std::filesystem::path& file, const std::string& text) { std::ofstream(file) << text; }

TEST(Experiment, SedsphCsvWithUnitsAndOffsets) {
  const auto dir = freshDirectory("experiment-csv");
  write(dir / "bed.csv", std::string(kExperimentMagic) + "\n# source: lab\n# curve: bed\n# time_s: 2.8\n"
                         "# time_origin: overtopping_start\n# units: cm\n# x_offset_m: 1.0\n# reference_height_m: 0.2\n"
                         "x,z\n10,20\n30,5.5\n");
  const Measurement m = readExperimentCsv(dir / "bed.csv");
  EXPECT_EQ(m.curve, CurveKind::Bed);
  EXPECT_DOUBLE_EQ(m.time, 2.8);
  EXPECT_EQ(m.timeOrigin, "overtopping_start");
  ASSERT_TRUE(m.referenceHeight.has_value());
  EXPECT_DOUBLE_EQ(*m.referenceHeight, 0.2);
  ASSERT_EQ(m.points.size(), 2u);
  EXPECT_NEAR(m.points[0].x, 1.1, kParse);   // 10 cm + 1 m
  EXPECT_NEAR(m.points[1].z, 0.055, kParse);
}

TEST(Experiment, SedsphCsvErrorsNameTheProblem) {
  const auto dir = freshDirectory("experiment-bad");
  write(dir / "a.csv", std::string(kExperimentMagic) + "\n# source: s\n# curve: bed\n# units: m\nx,z\n0,0\n1,1\n");
  write(dir / "b.csv", std::string(kExperimentMagic) + "\n# source: s\n# curve: bed\n# time_s: 1\n# units: ft\nx,z\n0,0\n1,1\n");
  const auto message = [](const std::filesystem::path& f) {
    try {
      readExperimentCsv(f);
    } catch (const ExtractError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(dir / "a.csv").find("'time_s' missing"), std::string::npos);
  EXPECT_NE(message(dir / "b.csv").find("valid: m, cm, mm"), std::string::npos);
  EXPECT_NE(message(dir / "none.csv").find("no such experiment file"), std::string::npos);
}

TEST(Experiment, WebPlotDigitizerFromCommandLine) {
  const auto dir = freshDirectory("wpd-cli");
  write(dir / "wpd.csv", "x,y\n100,40\n200,45.5\n");   // WebPlotDigitizer export, mm, with its header line
  WpdSettings s;
  s.units = "mm";
  s.zOffset = 0.01;
  s.time = 5.7;
  const Measurement m = readWebPlotDigitizer(dir / "wpd.csv", s);
  ASSERT_EQ(m.points.size(), 2u);
  EXPECT_NEAR(m.points[1].x, 0.2, kParse);
  EXPECT_NEAR(m.points[1].z, 0.0555, kParse);
  EXPECT_DOUBLE_EQ(m.time, 5.7);
  EXPECT_THROW(readWebPlotDigitizer(dir / "wpd.csv", WpdSettings{}), ExtractError);   // no units, no time
}

TEST(Experiment, WebPlotDigitizerSidecarAndOverride) {
  const auto dir = freshDirectory("wpd-sidecar");
  write(dir / "t2.8.csv", "0.5,0.1\n0.6,0.12\n");
  write(dir / "t2.8.csv.toml", "units = \"m\"\ntime_s = 2.8\ncurve = \"bed\"\nx_offset_m = 1.0\nreference_height_m = 0.2\n");
  WpdSettings cli;
  cli.time = 3.0;   // the command line wins over the sidecar
  const auto all = loadMeasurements({dir / "t2.8.csv"}, cli);
  ASSERT_EQ(all.size(), 1u);
  EXPECT_EQ(all[0].curve, CurveKind::Bed);
  EXPECT_DOUBLE_EQ(all[0].time, 3.0);
  EXPECT_NEAR(all[0].points[0].x, 1.5, kParse);
  write(dir / "t2.8.csv.toml", "unit = \"m\"\n");
  EXPECT_THROW(loadMeasurements({dir / "t2.8.csv"}, cli), ExtractError);   // misspelt key, listed valid ones
}

TEST(Experiment, ShippedDamBreakFilesEqualTheOriginalsInMetres) {
  const auto all = loadMeasurements({kExperimentDir}, WpdSettings{});
  ASSERT_EQ(all.size(), 4u);
  const double times[] = {0.156, 0.281, 0.406, 0.531};
  const int originals[] = {1, 3, 5, 7};
  for (std::size_t k = 0; k < all.size(); ++k) {
    const Measurement& m = all[k];
    EXPECT_DOUBLE_EQ(m.time, times[k]);
    EXPECT_EQ(m.curve, CurveKind::FreeSurface);
    EXPECT_DOUBLE_EQ(m.referenceHeight.value_or(0.0), 0.15);
    std::ifstream in(kExperimentDir / "original" / ("d38_" + std::to_string(originals[k]) + ".csv"));
    std::string line;
    std::getline(in, line);   // header "x coord, y coord, z coord"
    std::size_t n = 0;
    for (; std::getline(in, line); ++n) {
      const auto cells = splitList(line);
      double xcm = 0.0, ycm = 0.0;
      ASSERT_TRUE(parseNumber(cells[0], xcm) && parseNumber(cells[1], ycm));
      ASSERT_LT(n, m.points.size());
      EXPECT_NEAR(m.points[n].x, xcm / 100.0, kParse);
      EXPECT_NEAR(m.points[n].z, ycm / 100.0, kParse);
    }
    EXPECT_EQ(n, m.points.size());
  }
}

}  // namespace
}  // namespace sedsph::extract::test
