#pragma once
// Measured curves: the sedsph experiment CSV (a `# key: value` header, then x,z) and the WebPlotDigitizer
// CSV export with its settings from the command line or a sidecar NAME.csv.toml (docs/extract.md).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "curve.hpp"

namespace sedsph::extract {

/// First line of a sedsph experiment CSV; the number is the format version.
inline constexpr const char* kExperimentMagic = "# sedsph-experiment: 1";

struct Measurement {
  std::filesystem::path file;
  std::string source;                 // where the numbers come from
  CurveKind curve = CurveKind::FreeSurface;
  double time = 0.0;                  // s, on the clock of timeOrigin
  std::string timeOrigin;             // seconds or a summary.json event; empty: the report's --time-origin
  std::string timeOriginNote;
  std::optional<double> referenceHeight;   // m, for the percentage error
  std::string referenceHeightNote;
  Polyline points;                    // solver coordinates, m, in digitised order
};

/// Settings of a WebPlotDigitizer file; a field left unset comes from the sidecar NAME.csv.toml.
struct WpdSettings {
  std::optional<std::string> units;          // m | cm | mm
  std::optional<double> xOffset, zOffset;    // m, added after the unit conversion
  std::optional<double> time;                // s
  std::optional<std::string> curve, timeOrigin, source;
  std::optional<double> referenceHeight;     // m
};

/// Metres per unit: m, cm, mm; throws naming `where` and the valid units.
double unitScale(const std::string& units, const std::string& where);

Measurement readExperimentCsv(const std::filesystem::path& file);
Measurement readWebPlotDigitizer(const std::filesystem::path& file, const WpdSettings& cli);
/// Each path is a sedsph experiment CSV, a WebPlotDigitizer CSV, or a directory whose *.csv files with the
/// sedsph header are read (sorted by time). Throws when nothing is found.
std::vector<Measurement> loadMeasurements(const std::vector<std::filesystem::path>& paths, const WpdSettings& cli);

}  // namespace sedsph::extract
