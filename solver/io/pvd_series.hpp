#pragma once
// The .pvd collection that makes ParaView read the frames as one time series. Rewritten atomically
// after every frame, so it lists complete frames only.
#include <string>
#include <vector>

namespace sedsph {

class PvdSeries {
 public:
  struct Entry {
    double time;       // s
    std::string file;  // relative to the .pvd
  };
  explicit PvdSeries(std::string path) : path_(std::move(path)) {}
  void add(double time, const std::string& file);
  void write() const;
  const std::vector<Entry>& entries() const { return entries_; }
  std::vector<Entry>& entries() { return entries_; }

 private:
  std::string path_;
  std::vector<Entry> entries_;
};

}  // namespace sedsph
