#include "io/json_writer.hpp"

#include <cmath>
#include <cstdio>
#include <iomanip>

namespace sedsph {

void JsonWriter::prefix(std::string_view key) {
  if (!first_.back()) os_ << ',';
  first_.back() = false;
  if (first_.size() > 1) os_ << '\n' << std::string(2 * (first_.size() - 1), ' ');
  if (!key.empty()) os_ << quote(key) << ": ";
}

std::string JsonWriter::quote(std::string_view s) {
  std::string out = "\"";
  for (char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "\\u%04x", c);
          out += buf;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}

JsonWriter& JsonWriter::beginObject(std::string_view key) {
  prefix(key);
  os_ << '{';
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::endObject() {
  first_.pop_back();
  os_ << '\n' << std::string(2 * (first_.size() - 1), ' ') << '}';
  return *this;
}

JsonWriter& JsonWriter::beginArray(std::string_view key) {
  prefix(key);
  os_ << '[';
  first_.push_back(true);
  return *this;
}

JsonWriter& JsonWriter::endArray() {
  first_.pop_back();
  os_ << '\n' << std::string(2 * (first_.size() - 1), ' ') << ']';
  return *this;
}

JsonWriter& JsonWriter::value(std::string_view key, double v) {
  prefix(key);
  if (std::isfinite(v))
    os_ << std::setprecision(10) << v;
  else
    os_ << "null";
  return *this;
}

JsonWriter& JsonWriter::null(std::string_view key) {
  prefix(key);
  os_ << "null";
  return *this;
}

JsonWriter& JsonWriter::value(std::string_view key, long v) {
  prefix(key);
  os_ << v;
  return *this;
}

JsonWriter& JsonWriter::value(std::string_view key, bool v) {
  prefix(key);
  os_ << (v ? "true" : "false");
  return *this;
}

JsonWriter& JsonWriter::value(std::string_view key, std::string_view v) {
  prefix(key);
  os_ << quote(v);
  return *this;
}

}  // namespace sedsph
