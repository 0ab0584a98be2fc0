#pragma once
// A planning budget is a deadline on the monotonic clock. Planners poll `expired()` once per
// iteration (one clock read, ~20 ns through the vDSO), so they return within one iteration of
// the deadline; the simulator measures and records the overrun.
#include <chrono>

#include <time.h>

namespace replan {

using Clock = std::chrono::steady_clock;

inline double seconds_between(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

class Deadline {
 public:
  // A deadline `seconds` from now.
  static Deadline in(double seconds) {
    // Beyond ~30 years the conversion to clock ticks would overflow: treat as no deadline.
    if (!(seconds < 1e9)) return never();
    Deadline d;
    d.end_ =
        Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    return d;
  }
  // A deadline that never expires (iteration-bounded or exhaustive use).
  static Deadline never() {
    Deadline d;
    d.end_ = Clock::time_point::max();
    return d;
  }
  bool expired() const { return Clock::now() >= end_; }
  Clock::time_point end() const { return end_; }

 private:
  Clock::time_point end_{};
};

class Stopwatch {
 public:
  Stopwatch() : start_(Clock::now()) {}
  double seconds() const { return seconds_between(start_, Clock::now()); }

 private:
  Clock::time_point start_;
};

// CPU time the calling thread has used, seconds (CLOCK_THREAD_CPUTIME_ID). Beside a wall-clock
// Stopwatch it tells a thread that computed for its budget from one that waited for a core.
inline double thread_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace replan
