#pragma once
// Runs an extract executable as a user would, capturing its exit code and its output.
#include <string>

namespace sedsph::extract::test {

struct CommandResult {
  int exitCode = -1;
  std::string output;   // stdout and stderr
};

/// Runs `executable args` through the shell; arguments are passed as written (quote paths yourself).
CommandResult runCommand(const std::string& executable, const std::string& args);
/// The whole file as a string ("" when missing).
std::string readText(const std::string& path);

}  // namespace sedsph::extract::test
