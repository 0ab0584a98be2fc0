#pragma once
// How far a call overruns its deadline, measured so that a loaded machine does not make it
// look worse than the code is. Two upper bounds on the time the code itself spends after the
// deadline are taken and the smaller is kept:
// - wall: the time from the deadline to the return. Includes any time the thread spent
//   preempted by other processes (up to a scheduler slice, several ms, on a loaded machine).
// - cpu: the CPU time the calling thread used after the deadline. A watcher thread wakes at
//   the deadline (spinning through its last millisecond) and reads the caller's CPU clock; the
//   caller reads it again on return. CPU time grows no faster than wall time, so adding how
//   late the watcher read keeps it a bound however late that was. Preemption of the caller
//   does not count.
// Either is an upper bound on the code's own overrun; a late watcher (a loaded machine) makes
// `cpu` loose, preemption makes `wall` loose. Both at once happen on a loaded machine (when
// both threads wait for a CPU at the deadline), so best_overrun repeats a measurement whose
// watcher was late, and only measurements with a punctual watcher can fail a case. Time the code reports as
// not counted against its budget (PlanResult::uncounted_seconds: RRT^X's change detection, the OMPL bridge's
// teardown) is subtracted from both, as the simulator subtracts it from a query's planning time.
#include <pthread.h>
#include <sys/prctl.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <thread>
#include <type_traits>

#include "replan/core/deadline.hpp"
#include "sanitizers.hpp"

namespace replan::testing_overrun {

// Under AddressSanitizer every instruction after the deadline costs several times more (shadow
// checks, instrumented allocation and freeing), so a bound on the code's own overrun scales by
// this factor there. The faults these tests guard against overran by 16 ms to 17 s.
inline constexpr double kInstrumentationSlowdown = testing_support::kUnderAddressSanitizer ? 20.0 : 1.0;

inline double cpu_seconds(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Overrun {
  double wall = 0.0;   // seconds from the deadline to the return (0 if it returned before)
  double cpu = 0.0;    // bound on the caller's CPU seconds after the deadline
  double late = 0.0;   // how late the watcher read the caller's CPU clock (the bound's slack)
  double query = 0.0;  // the call's seconds, less what it did not count
  double best() const { return std::min(wall, cpu); }
};

// Runs f(deadline) with a deadline `budget` seconds from now and measures its overrun. f may
// return the seconds it did not count against the budget.
template <class F>
Overrun measure_overrun(double budget, F&& f) {
  clockid_t caller_clock{};
  pthread_getcpuclockid(pthread_self(), &caller_clock);
  const Clock::time_point started = Clock::now();
  const Deadline deadline = Deadline::in(budget);
  double cpu_at_wake = 0.0, late = 0.0;
  std::thread watcher([&] {
    // Asleep until shortly before the deadline (timer slack 1 us, not the default 50), then
    // spinning: a woken thread can wait for a CPU on a loaded machine, a running one cannot.
    prctl(PR_SET_TIMERSLACK, 1UL, 0, 0, 0);
    std::this_thread::sleep_until(deadline.end() - std::chrono::microseconds(1000));
    while (!deadline.expired()) {
    }
    cpu_at_wake = cpu_seconds(caller_clock);  // then the time: a delay between only adds slack
    late = seconds_between(deadline.end(), Clock::now());
  });
  double uncounted = 0.0;
  try {
    if constexpr (std::is_void_v<decltype(f(deadline))>)
      f(deadline);
    else
      uncounted = f(deadline);
  } catch (...) {
    watcher.join();  // a joinable thread must not be destroyed: the exception goes on to the test
    throw;
  }
  const Clock::time_point returned =
      Clock::now() - std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(uncounted));
  const double cpu_at_return = cpu_seconds(caller_clock);
  watcher.join();
  Overrun o;
  o.late = late;
  o.query = seconds_between(started, returned);
  if (returned <= deadline.end()) return o;  // on time: both 0
  o.wall = seconds_between(deadline.end(), returned);
  // If the watcher woke after the return, nothing was read too late: the bound is the wall.
  o.cpu = std::max(0.0, cpu_at_return - cpu_at_wake - uncounted) + late;
  o.cpu = std::min(o.cpu, o.wall);
  return o;
}

// The best of several measurements of f (prepare() runs before each, untimed), stopping at
// the first below `bound`. A measurement above it counts only when its watcher was punctual
// (late by at most bound / 4): after `conclusive` of those, or `attempts` in all, the best is
// returned.
template <class Prepare, class F>
Overrun best_overrun(double budget, double bound, Prepare&& prepare, F&& f, int conclusive = 3,
                     int attempts = 12) {
  Overrun best{1e300, 1e300, 0.0};
  for (int i = 0, punctual = 0; i < attempts && punctual < conclusive; ++i) {
    prepare();
    const Overrun o = measure_overrun(budget, f);
    if (o.best() < best.best()) best = o;
    if (best.best() < bound) break;
    punctual += o.late <= bound / 4;
  }
  return best;
}
template <class F>
Overrun best_overrun(double budget, double bound, F&& f) {
  return best_overrun(
      budget, bound, [] {}, f);
}

}  // namespace replan::testing_overrun
