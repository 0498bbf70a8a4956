#pragma once
// A minimal JSON writer for the run summary (objects, arrays, numbers, strings, booleans).
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace sedsph {

class JsonWriter {
 public:
  JsonWriter& beginObject(std::string_view key = {});
  JsonWriter& endObject();
  JsonWriter& beginArray(std::string_view key = {});
  JsonWriter& endArray();
  JsonWriter& value(std::string_view key, double v);
  JsonWriter& value(std::string_view key, long v);
  JsonWriter& value(std::string_view key, std::size_t v) { return value(key, static_cast<long>(v)); }
  JsonWriter& value(std::string_view key, int v) { return value(key, static_cast<long>(v)); }
  JsonWriter& value(std::string_view key, bool v);
  JsonWriter& value(std::string_view key, std::string_view v);
  JsonWriter& value(std::string_view key, const char* v) { return value(key, std::string_view(v)); }
  JsonWriter& null(std::string_view key);
  std::string str() const { return os_.str() + "\n"; }

 private:
  void prefix(std::string_view key);
  static std::string quote(std::string_view s);
  std::ostringstream os_;
  std::vector<bool> first_{true};
};

}  // namespace sedsph
