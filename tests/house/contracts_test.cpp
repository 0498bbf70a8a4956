// Contracts between the C++ executables and their readers in Python and extract/: the exit codes the
// study runner explains, and the summary.json keys the study scripts and extract-report read.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include "exit_codes.hpp"
#include "run_case.hpp"

namespace sedsph {
namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// stdout of a shell command.
std::string capture(const std::string& command) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return out;
  char buffer[256];
  while (fgets(buffer, sizeof buffer, pipe)) out += buffer;
  pclose(pipe);
  return out;
}

TEST(Contracts, TheStudyRunnerExplainsEveryFailureExitCode) {
  const std::string scripts = test::source("scripts");
  const std::string keys = capture("cd '" + scripts + "' && python3 -c 'from sedsph_study.runs import EXIT_MEANING; "
                                   "print(\" \".join(str(k) for k in sorted(EXIT_MEANING)))'");
  std::ostringstream expected;
  expected << kExitBadInput << " " << kExitUnstable << " " << kExitIo << " " << kExitStopped << "\n";
  EXPECT_EQ(keys, expected.str()) << "scripts/sedsph_study/runs.py EXIT_MEANING must name the failure codes of "
                                     "common/exit_codes.hpp";
  EXPECT_EQ(kExitOk, 0);
}

/// Top-level summary.json keys a reader asks for, found by the patterns its code uses.
std::set<std::string> keysRead(const fs::path& file, const std::regex& pattern) {
  std::set<std::string> keys;
  const std::string text = slurp(file);
  for (auto m = std::sregex_iterator(text.begin(), text.end(), pattern); m != std::sregex_iterator(); ++m)
    keys.insert((*m)[1].str());
  return keys;
}

TEST(Contracts, EverySummaryKeyItsReadersUseIsWritten) {
  const std::string dir = test::scratchDir("contracts_summary");
  const auto r = test::solve({test::source("cases/hydrostatic_tank/scene.toml"), "--out", dir + "/run", "--steps",
                              "3", "--threads", "1"});
  ASSERT_EQ(r.exitCode, kExitOk) << r.output;
  const std::string summary = slurp(dir + "/run/summary.json");
  ASSERT_FALSE(summary.empty());

  std::map<std::string, std::set<std::string>> readers;
  const std::regex python(R"((?:summary|\bs)(?:\.get\(|\[)\"(\w+)\")");
  for (const auto& entry : fs::recursive_directory_iterator(test::source("scripts")))
    if (entry.path().extension() == ".py")
      for (const auto& k : keysRead(entry.path(), python)) readers[k].insert(entry.path().filename().string());
  const std::regex jsoncpp(R"(root(?:\.get\(|\[)\"(\w+)\")");
  for (const auto& k : keysRead(test::source("extract/run_summary.cpp"), jsoncpp))
    readers[k].insert("extract/run_summary.cpp");
  ASSERT_GE(readers.size(), 8u) << "the reader patterns found too few keys: are they still right?";

  // Written only when a run fails (run/runner.cpp), which a three-step run does not.
  const std::set<std::string> kOnFailure = {"failure"};
  for (const auto& [key, files] : readers) {
    if (kOnFailure.count(key)) continue;
    std::string who;
    for (const auto& f : files) who += " " + f;
    EXPECT_NE(summary.find("\"" + key + "\""), std::string::npos)
        << "summary.json has no key '" << key << "', read by" << who;
  }
}

}  // namespace
}  // namespace sedsph
