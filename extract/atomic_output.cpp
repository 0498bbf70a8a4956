// AtomicOutput: see atomic_output.hpp.
#include "atomic_output.hpp"

#include <fstream>

#include "extract_error.hpp"

namespace sedsph::extract {
namespace {

std::filesystem::path temporary(const std::filesystem::path& target) { return target.string() + ".tmp"; }

}  // namespace

AtomicOutput::~AtomicOutput() {
  if (committed_) return;
  std::error_code ignored;
  for (const auto& t : targets_) std::filesystem::remove(temporary(t), ignored);
}

std::filesystem::path AtomicOutput::reserve(const std::filesystem::path& target) {
  if (target.has_parent_path()) {
    std::error_code ec;
    std::filesystem::create_directories(target.parent_path(), ec);
    if (ec) throw ExtractError(target.parent_path().string() + ": cannot create directory (" + ec.message() + ")");
  }
  targets_.push_back(target);
  return temporary(target);
}

void AtomicOutput::writeText(const std::filesystem::path& target, const std::string& text) {
  const auto tmp = reserve(target);
  std::ofstream out(tmp, std::ios::binary);
  out << text;
  if (!out.flush()) throw ExtractError(tmp.string() + ": cannot write");
}

std::vector<std::filesystem::path> AtomicOutput::commit() {
  for (const auto& t : targets_) {
    std::error_code ec;
    std::filesystem::rename(temporary(t), t, ec);
    if (ec) throw ExtractError(t.string() + ": cannot write (" + ec.message() + ")");
  }
  committed_ = true;
  return targets_;
}

}  // namespace sedsph::extract
