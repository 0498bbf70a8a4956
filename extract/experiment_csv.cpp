// readExperimentCsv and loadMeasurements: the sedsph experiment CSV (format in docs/extract.md).
#include <algorithm>
#include <fstream>
#include <map>

#include "extract_error.hpp"
#include "measurement.hpp"
#include "text.hpp"

namespace sedsph::extract {
namespace {

const std::vector<std::string> kRequiredKeys = {"source", "curve", "time_s", "units"};

bool hasMagic(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::string first;
  std::getline(in, first);
  return trim(first) == kExperimentMagic;
}

double number(const std::map<std::string, std::string>& keys, const std::string& key, const std::string& where) {
  double v = 0.0;
  if (!parseNumber(keys.at(key), v)) throw ExtractError(where + ": '" + key + "' is not a number: " + keys.at(key));
  return v;
}

}  // namespace

double unitScale(const std::string& units, const std::string& where) {
  if (units == "m") return 1.0;
  if (units == "cm") return 0.01;
  if (units == "mm") return 0.001;
  throw ExtractError(where + ": units '" + units + "' unknown; valid: m, cm, mm");
}

Measurement readExperimentCsv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ExtractError(file.string() + ": no such experiment file");
  std::map<std::string, std::string> keys;
  Polyline raw;
  std::string line;
  bool columns = false;
  for (int lineNo = 1; std::getline(in, line); ++lineNo) {
    const std::string where = file.string() + ":" + std::to_string(lineNo);
    const std::string t = trim(line);
    if (t.empty()) continue;
    if (t[0] == '#') {
      const auto colon = t.find(':');
      if (colon != std::string::npos) keys[trim(std::string_view(t).substr(1, colon - 1))] = trim(t.substr(colon + 1));
      continue;
    }
    if (!columns) {   // the column header line
      if (t != "x,z") throw ExtractError(where + ": expected the column header 'x,z', got '" + t + "'");
      columns = true;
      continue;
    }
    const auto cells = splitList(t);
    Point2 p;
    if (cells.size() != 2 || !parseNumber(cells[0], p.x) || !parseNumber(cells[1], p.z))
      throw ExtractError(where + ": expected two numbers 'x,z', got '" + t + "'");
    raw.push_back(p);
  }
  if (keys.count("sedsph-experiment") == 0)
    throw ExtractError(file.string() + ": not a sedsph experiment CSV (first line must be '" + kExperimentMagic + "')");
  for (const auto& k : kRequiredKeys)
    if (keys.count(k) == 0) throw ExtractError(file.string() + ": header key '" + k + "' missing; required: " + joinNames(kRequiredKeys));
  if (raw.size() < 2) throw ExtractError(file.string() + ": fewer than two x,z points");

  Measurement m;
  m.file = file;
  m.source = keys["source"];
  m.curve = parseCurveKind(keys["curve"]);
  m.time = number(keys, "time_s", file.string());
  m.timeOrigin = keys.count("time_origin") ? keys["time_origin"] : "";
  m.timeOriginNote = keys.count("time_origin_note") ? keys["time_origin_note"] : "";
  if (keys.count("reference_height_m")) m.referenceHeight = number(keys, "reference_height_m", file.string());
  m.referenceHeightNote = keys.count("reference_height_note") ? keys["reference_height_note"] : "";
  const double scale = unitScale(keys["units"], file.string());
  const double x0 = keys.count("x_offset_m") ? number(keys, "x_offset_m", file.string()) : 0.0;
  const double z0 = keys.count("z_offset_m") ? number(keys, "z_offset_m", file.string()) : 0.0;
  for (const auto& p : raw) m.points.push_back({scale * p.x + x0, scale * p.z + z0});
  return m;
}

std::vector<Measurement> loadMeasurements(const std::vector<std::filesystem::path>& paths, const WpdSettings& cli) {
  std::vector<Measurement> all;
  for (const auto& path : paths) {
    if (std::filesystem::is_directory(path)) {
      std::vector<std::filesystem::path> files;
      for (const auto& entry : std::filesystem::directory_iterator(path))
        if (entry.path().extension() == ".csv" && hasMagic(entry.path())) files.push_back(entry.path());
      if (files.empty()) throw ExtractError(path.string() + ": no sedsph experiment CSV (*.csv starting '" +
                                            kExperimentMagic + "') in this directory");
      std::sort(files.begin(), files.end());
      for (const auto& f : files) all.push_back(readExperimentCsv(f));
    } else if (!std::filesystem::is_regular_file(path)) {
      throw ExtractError(path.string() + ": no such experiment file or directory");
    } else {
      all.push_back(hasMagic(path) ? readExperimentCsv(path) : readWebPlotDigitizer(path, cli));
    }
  }
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.time < b.time; });
  return all;
}

}  // namespace sedsph::extract
