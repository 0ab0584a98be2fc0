#include "replan/cli/figures.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <system_error>

#include "replan/core/progress.hpp"

namespace replan::cli {

namespace fs = std::filesystem;

namespace {

std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (const char ch : s) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return q + "'";
}

// The candidates after the explicit ones, in the order they are tried.
std::vector<fs::path> default_locations() {
  std::vector<fs::path> out;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) out.push_back(exe.parent_path() / REPLAN_FIGURES_FROM_BINDIR);
  out.emplace_back(REPLAN_FIGURES_SOURCE);
  return out;
}

}  // namespace

std::string find_figures_script(const std::optional<std::string>& given) {
  if (given) return *given;
  if (const char* env = std::getenv("REPLAN_FIGURES_SCRIPT"); env != nullptr && *env != '\0') return env;
  for (const fs::path& candidate : default_locations()) {
    std::error_code ec;
    if (fs::exists(candidate, ec)) {
      const fs::path canonical = fs::weakly_canonical(candidate, ec);
      return ec ? candidate.string() : canonical.string();
    }
  }
  return "";
}

experiments::FigureDrawer figure_drawer(const std::string& python, const std::string& script,
                                        const std::vector<std::string>& formats, std::ostream* progress_out) {
  return [=](const std::string& figures_json, const std::string& figure_dir) -> std::string {
    std::error_code ec;  // a path too long to look up is as missing as an absent one
    if (script.empty() || !fs::exists(script, ec)) {
      std::string looked;
      for (const fs::path& p : default_locations())
        looked += (looked.empty() ? "" : ", ") + p.lexically_normal().string();
      return "the figure script figures.py was not found (" +
             (script.empty() ? "looked in " + looked : script) + "; give --figures-script FILE)";
    }
    std::string list;
    for (const auto& f : formats) list += (list.empty() ? "" : ",") + f;
    const std::string cmd = shell_quote(python) + " " + shell_quote(script) + " " +
                            shell_quote(figures_json) + " " + shell_quote(figure_dir) + " --formats " +
                            shell_quote(list) + " 2>&1";
    const fs::path log_path = fs::path(figure_dir) / "figures.log";
    std::ofstream log(log_path);
    FILE* pipe = ::popen(cmd.c_str(), "r");
    if (pipe == nullptr) return "cannot start '" + python + "'";
    std::unique_ptr<Progress> progress;
    std::string line, last;
    long long done = 0, total = 0;
    char buf[4096];
    while (std::fgets(buf, sizeof buf, pipe) != nullptr) {
      line += buf;
      if (line.empty() || line.back() != '\n') continue;  // a longer line goes on
      log << line << std::flush;
      line.pop_back();
      if (std::sscanf(line.c_str(), "figure %lld/%lld", &done, &total) == 2) {
        if (!progress)
          progress = std::make_unique<Progress>(progress_out, ::isatty(STDERR_FILENO) != 0, total, "figures");
        progress->update(done, done == total);
      } else if (!line.empty()) {
        last = line;
      }
      line.clear();
    }
    if (!line.empty()) {  // output that ended without a newline
      log << line << "\n";
      last = line;
    }
    if (progress && done < total) progress->update(done, true);  // a failure ends the bar's line too
    const int status = ::pclose(pipe);
    if (status == 0) return "";
    // The last line of the script's output says what went wrong.
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    return "'" + python + " " + script + "' failed (exit " + std::to_string(code) +
           "; see figures/figures.log): " + last;
  };
}

}  // namespace replan::cli
