#pragma once
// The steps of a run from its log.txt when it ran with `--progress 0` (one progress line per step:
// "... | dt 1.234e-05 s (cfl) | ..."), for tests that bound the time step.
#include <map>
#include <regex>
#include <string>

#include "run_case.hpp"

namespace sedsph::test {

struct StepLog {
  double minDt = 1e300;                  // s, over the steps not shortened to hit an output time
  std::map<std::string, long> limiters;  // steps per limiting criterion, "output" included
};

inline StepLog readStepLog(const std::string& runDir) {
  StepLog out;
  const std::string text = readText(runDir + "/log.txt");
  const std::regex line(R"(\| dt ([0-9.eE+-]+) s \(([a-z]+)\) \|)");
  for (auto it = std::sregex_iterator(text.begin(), text.end(), line); it != std::sregex_iterator(); ++it) {
    const std::string criterion = (*it)[2].str();
    ++out.limiters[criterion];
    if (criterion != "output") out.minDt = std::min(out.minDt, std::stod((*it)[1].str()));
  }
  return out;
}

}  // namespace sedsph::test
