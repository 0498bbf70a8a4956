#pragma once
// All-or-nothing output: every file is first written as NAME.tmp and renamed only by commit(), after all
// of them were produced; files not committed are removed, so a failure leaves no partial output.
#include <filesystem>
#include <string>
#include <vector>

namespace sedsph::extract {

class AtomicOutput {
 public:
  AtomicOutput() = default;
  AtomicOutput(const AtomicOutput&) = delete;
  AtomicOutput& operator=(const AtomicOutput&) = delete;
  ~AtomicOutput();

  /// The temporary path to write `target` to (creates the parent directory).
  std::filesystem::path reserve(const std::filesystem::path& target);
  /// Writes `text` to the temporary file of `target`; throws naming the file on failure.
  void writeText(const std::filesystem::path& target, const std::string& text);
  /// Renames every temporary file to its target; returns the targets in reservation order.
  std::vector<std::filesystem::path> commit();

 private:
  std::vector<std::filesystem::path> targets_;
  bool committed_ = false;
};

}  // namespace sedsph::extract
