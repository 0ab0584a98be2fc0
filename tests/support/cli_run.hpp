#pragma once
// Running the `replan` binary from a test: its exit status and stdout, a scratch directory per
// test, JSON files. REPLAN_CLI is the binary's path (tests/CMakeLists.txt).
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sanitizers.hpp"

namespace testing_cli {

struct CliResult {
  int status = -1;
  std::string out;
};

// A started shell command's stdout, read to the end, and its exit status (-1 if it did not
// start or did not exit). Starting several with popen before finishing any runs them at once.
inline CliResult finish_shell(FILE* pipe) {
  CliResult r;
  if (pipe == nullptr) return r;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, pipe)) > 0;) r.out.append(buf, n);
  const int raw = pclose(pipe);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

// A shell command's exit status and stdout.
inline CliResult run_shell(const std::string& cmd) { return finish_shell(popen(cmd.c_str(), "r")); }

// `replan ARGS` once per entry, all started before any is waited for (stdout and stderr
// together): how shards started at the same moment are tried.
inline std::vector<CliResult> run_cli_at_once(const std::vector<std::string>& args) {
  std::vector<FILE*> pipes;
  for (const auto& a : args)
    pipes.push_back(popen(("'" + std::string(REPLAN_CLI) + "' " + a + " 2>&1").c_str(), "r"));
  std::vector<CliResult> results;
  for (FILE* p : pipes) results.push_back(finish_shell(p));
  return results;
}

// `replan ARGS`: its stdout (stderr dropped), or with run_cli_stderr its stderr (stdout dropped).
inline CliResult run_cli(const std::string& args) {
  return run_shell(std::string("'") + REPLAN_CLI + "' " + args + " 2>/dev/null");
}
inline CliResult run_cli_stderr(const std::string& args) {
  return run_shell(std::string("'") + REPLAN_CLI + "' " + args + " 2>&1 >/dev/null");
}

// Peak-memory checks mean nothing under AddressSanitizer: its quarantine keeps freed memory
// resident.
inline constexpr bool kMeasuresMemory = !replan::testing_support::kUnderAddressSanitizer;

// `replan ARGS` (output dropped): its exit status and its peak resident set, KiB.
struct CliPeak {
  int status = -1;
  long max_rss_kib = 0;
};
inline CliPeak run_cli_peak_rss(const std::string& args) {
  CliPeak r;
  const std::string cmd = std::string("exec '") + REPLAN_CLI + "' " + args + " >/dev/null 2>&1";
  const pid_t pid = ::fork();
  if (pid < 0) return r;
  if (pid == 0) {
    ::execl("/bin/sh", "sh", "-c", cmd.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int raw = 0;
  struct rusage use {};
  if (::wait4(pid, &raw, 0, &use) != pid) return r;
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.max_rss_kib = use.ru_maxrss;
  return r;
}

inline std::filesystem::path scratch_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() /
             ("replan_test_" + std::to_string(getpid()) + "_" + info->name());
  std::filesystem::create_directories(dir);
  return dir;
}

inline nlohmann::json read_json(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::json::parse(in);
}

}  // namespace testing_cli
