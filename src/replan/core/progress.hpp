#pragma once
// The progress of a long job counted in items (runs, figures): a bar redrawn in place with the
// elapsed time and an ETA on a terminal, else a plain line every 10% of the items or every 30 s.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ostream>
#include <string>
#include <utility>

#include "replan/core/deadline.hpp"

namespace replan {

class Progress {
 public:
  // out == nullptr or total == 0: silent. `unit` names the items ("runs", "figures").
  Progress(std::ostream* out, bool bar, std::int64_t total, std::string unit);
  // `done` items finished; final = the job ended (ends the bar's line).
  void update(std::int64_t done, bool final = false);

 private:
  std::ostream* out_;
  bool bar_;
  std::int64_t total_;
  std::string unit_;
  Stopwatch watch_;
  double last_ = 0.0;
};

namespace detail {

inline std::string clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "--:--";
  const long s = std::lround(seconds);
  char buf[32];
  if (s >= 3600)
    std::snprintf(buf, sizeof buf, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else
    std::snprintf(buf, sizeof buf, "%ld:%02ld", s / 60, s % 60);
  return buf;
}

}  // namespace detail

inline Progress::Progress(std::ostream* out, bool bar, std::int64_t total, std::string unit)
    : out_(out), bar_(bar), total_(total), unit_(std::move(unit)) {}

inline void Progress::update(std::int64_t done, bool final) {
  if (out_ == nullptr || total_ == 0) return;
  const double t = watch_.seconds();
  const double eta = done > 0 ? t / static_cast<double>(done) * static_cast<double>(total_ - done) : NAN;
  const double frac = static_cast<double>(done) / static_cast<double>(total_);
  char buf[200];
  if (bar_) {
    if (!final && t - last_ < 0.2) return;
    last_ = t;
    constexpr int width = 30;
    const int filled = static_cast<int>(frac * width);
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, '.');
    std::snprintf(buf, sizeof buf, "\r[%s] %lld/%lld %s %3.0f%%  elapsed %s  ETA %s ", bar.c_str(),
                  static_cast<long long>(done), static_cast<long long>(total_), unit_.c_str(), 100.0 * frac,
                  detail::clock_text(t).c_str(), detail::clock_text(eta).c_str());
    *out_ << buf << (final ? "\n" : "") << std::flush;
    return;
  }
  // Plain lines: every 10% or every 30 s, whichever comes first.
  const std::int64_t step = std::max<std::int64_t>(1, total_ / 10);
  if (!final && done % step != 0 && t - last_ < 30.0) return;
  if (final && done % step == 0) return;  // already printed
  last_ = t;
  std::snprintf(buf, sizeof buf, "  %lld/%lld %s (%.0f%%), elapsed %s, ETA %s\n",
                static_cast<long long>(done), static_cast<long long>(total_), unit_.c_str(), 100.0 * frac,
                detail::clock_text(t).c_str(), detail::clock_text(eta).c_str());
  *out_ << buf << std::flush;
}

}  // namespace replan
