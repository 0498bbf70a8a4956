// readSummary: the fields of summary.json that extract uses (docs/output-format.md), via VTK's jsoncpp.
#include <fstream>

#include <vtk_jsoncpp.h>

#include "extract_error.hpp"
#include "run.hpp"

namespace sedsph::extract {

RunSummary readSummary(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw ExtractError(file.string() + ": cannot open");
  Json::CharReaderBuilder builder;
  Json::Value root;
  std::string errors;
  if (!Json::parseFromStream(builder, in, &root, &errors) || !root.isObject())
    throw ExtractError(file.string() + ": not valid JSON (" + errors + ")");
  RunSummary s;
  s.file = file;
  s.status = root.get("status", "").asString();
  s.caseName = root.get("case", "").asString();
  s.dr = root.get("dr", 0.0).asDouble();
  s.timeEnd = root.get("time_end", 0.0).asDouble();
  s.wallSeconds = root.get("wall_seconds", 0.0).asDouble();
  s.steps = root.get("steps", 0).asInt64();
  s.threads = root.get("threads", 0).asInt();
  s.ranks = root.get("ranks", 1).asInt();
  const Json::Value& particles = root["particles"];
  if (particles.isObject()) s.particles = particles.get("total", 0).asInt64();
  const Json::Value& events = root["events"];
  if (events.isObject())
    for (const auto& name : events.getMemberNames())
      if (events[name].isNumeric()) s.events[name] = events[name].asDouble();
  return s;
}

}  // namespace sedsph::extract
