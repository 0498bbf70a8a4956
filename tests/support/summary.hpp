#pragma once
// Reads numbers out of a run's summary.json for tests (the layout of io/json_writer: one key per line).
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "run_case.hpp"

namespace sedsph::test {

/// The text of `"key": value` following the object `"outer": {` (or anywhere when outer is empty).
inline std::optional<std::string> summaryValue(const std::string& json, const std::string& outer,
                                               const std::string& key) {
  std::size_t from = 0;
  if (!outer.empty()) {
    from = json.find("\"" + outer + "\": {");
    if (from == std::string::npos) return std::nullopt;
  }
  std::smatch m;
  const std::string tail = json.substr(from);
  if (!std::regex_search(tail, m, std::regex("\"" + key + "\": ([^,\\n]+)"))) return std::nullopt;
  std::string v = m[1].str();
  if (!v.empty() && v.front() == '"') v = v.substr(1, v.size() - 2);
  return v;
}

/// The number of `"key": value` as summaryValue finds it; NaN where it is missing.
inline double summaryNumber(const std::string& json, const std::string& outer, const std::string& key) {
  return std::stod(summaryValue(json, outer, key).value_or("nan"));
}

/// Every value of `"key": number` in the order written: a per-frame series of "frame_values".
inline std::vector<double> summarySeries(const std::string& json, const std::string& key) {
  std::vector<double> out;
  const std::regex re("\"" + key + "\": ([-+0-9.eE]+)");
  for (auto it = std::sregex_iterator(json.begin(), json.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back(std::stod((*it)[1].str()));
  return out;
}

}  // namespace sedsph::test
