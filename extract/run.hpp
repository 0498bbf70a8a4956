#pragma once
// A run as extract sees it (docs/output-format.md): the frames listed by its .pvd, its summary.json, and
// the time bookkeeping of --time-origin and --times.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sedsph::extract {

struct FrameEntry {
  double time = 0.0;               // timestep attribute of the .pvd, s (the run's own clock)
  std::filesystem::path file;      // absolute or relative to the working directory
};

/// What extract uses from summary.json.
struct RunSummary {
  std::filesystem::path file;
  std::string status;              // "running" | "complete" | "stopped" | "failed"
  std::string caseName;
  double dr = 0.0;                 // m
  double timeEnd = 0.0;            // s
  double wallSeconds = 0.0;        // s
  std::int64_t steps = 0;
  std::int64_t particles = 0;      // particles.total
  int threads = 0;                 // OpenMP threads of each rank
  int ranks = 1;                   // MPI ranks (summaries before 2026-12-23 have none: 1)
  std::map<std::string, double> events;   // named times, s
};

class Run {
 public:
  /// `path` is a run directory (holding particles.pvd) or a .pvd file.
  static Run open(const std::filesystem::path& path);

  const std::filesystem::path& pvd() const { return pvd_; }
  const std::filesystem::path& dir() const { return dir_; }
  const std::vector<FrameEntry>& frames() const { return frames_; }
  bool hasSummary() const { return hasSummary_; }
  /// Throws naming the missing RUN/summary.json.
  const RunSummary& summary() const;

  /// `spec` is a number of seconds or an event name from summary.json; returns seconds on the run's clock.
  double timeOrigin(const std::string& spec) const;
  /// Index of the frame nearest to `origin + shiftedTime`; it must lie within half an output interval,
  /// else the error names the available range in the shifted clock.
  std::size_t frameAt(double shiftedTime, double origin) const;

 private:
  std::filesystem::path pvd_, dir_;
  std::vector<FrameEntry> frames_;
  RunSummary summary_;
  bool hasSummary_ = false;
};

/// The entries of a ParaView collection file, sorted by time (stable).
std::vector<FrameEntry> readPvd(const std::filesystem::path& pvd);
/// Parses summary.json; throws naming the file when it is not valid JSON.
RunSummary readSummary(const std::filesystem::path& file);

}  // namespace sedsph::extract
