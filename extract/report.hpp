#pragma once
// extract-report as a library call: runs x times -> norms against a measurement or a reference run ->
// table.md / table.csv / table.tex and norms.csv (docs/extract.md).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "curve.hpp"
#include "measurement.hpp"
#include "tables.hpp"

namespace sedsph::extract {

struct ReportOptions {
  std::vector<std::filesystem::path> runs;
  std::optional<std::string> curve;          // default: the measurements' curve
  CurveSettings curveSettings;               // kind is set from `curve`
  double dx = 0.0;                           // m; <= 0: dr/2 of each run
  std::vector<std::filesystem::path> experiment;   // files or directories; empty: vs the finest run
  WpdSettings wpd;
  std::optional<std::string> timeOrigin;     // default: each measurement's time_origin, else 0
  std::string times;                         // without experiment: the rows ("0.1,0.2" or "all")
  std::optional<double> referenceHeight;     // m; default: the measurements' reference_height_m
  std::vector<std::string> formats = {"md", "csv", "tex"};
  std::filesystem::path out = "report";
  bool allowIncomplete = false;
};

/// The table without writing it (also what the tests inspect).
ErrorTable buildReport(const ReportOptions& options);
/// Builds the table and writes the requested formats plus norms.csv into options.out atomically.
std::vector<std::filesystem::path> runReport(const ReportOptions& options);

}  // namespace sedsph::extract
