#pragma once
// The run log: lines to the console (stderr) and to RUN/log.txt, and the progress line of long runs
// (simulated time, steps per second, limiting time-step criterion, ETA).
#include <chrono>
#include <fstream>
#include <string>
#include <string_view>

namespace sedsph {

class RunLog {
 public:
  RunLog() = default;
  void open(const std::string& path, bool append);
  void setQuiet(bool quiet) { quiet_ = quiet; }
  void line(std::string_view text);

 private:
  std::ofstream file_;
  bool quiet_ = false;
};

class Progress {
 public:
  Progress(double tStart, double tEnd, double intervalSeconds);
  /// Returns a progress line when the interval has passed since the last one, else "".
  std::string update(double t, long step, double dt, std::string_view limiter, bool force = false);

 private:
  using Clock = std::chrono::steady_clock;
  double tEnd_, interval_;
  Clock::time_point last_;
  double lastT_;
  long lastStep_ = -1;
};

std::string formatDuration(double seconds);  // "1:02:03"

}  // namespace sedsph
