#pragma once
// The wall time of a scope, added to a counter: the decomposition's share of a run (its exchanges, waiting
// for the other ranks included), the velocity gradient's and the kernel values' shares of the cost report.
#include <chrono>

namespace sedsph {

/// Adds the wall time of its scope to a counter, s.
class Stopwatch {
 public:
  explicit Stopwatch(double& total) : total_(total), t0_(std::chrono::steady_clock::now()) {}
  ~Stopwatch() { total_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count(); }
  Stopwatch(const Stopwatch&) = delete;
  Stopwatch& operator=(const Stopwatch&) = delete;

 private:
  double& total_;
  std::chrono::steady_clock::time_point t0_;
};

}  // namespace sedsph
