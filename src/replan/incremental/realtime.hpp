#pragma once
// --realtime: make wall-clock budgets measure the planner rather than the machine. Pins the
// process (or each worker thread to its own CPU), asks for SCHED_FIFO and locks memory, each as
// far as the privileges allow; never fails for a missing privilege, but says what it obtained.
// Every operating-system call of it is in realtime.cpp.
#include <string>
#include <vector>

namespace replan {

inline constexpr int kRealtimePriority = 50;  // SCHED_FIFO priority: mid-range of 1 ... 99

struct RealtimeSetup {
  std::vector<int> cpus;  // the CPU of each worker (cpus[j] for worker j); one CPU for one job
  bool pinned = false, fifo = false, locked = false;
  // One line, e.g. "realtime: pinned to CPU 1; SCHED_FIFO priority 50: yes; mlockall: no
  // (Operation not permitted)": printed on stderr and recorded with the results.
  std::string description;
};

// The CPUs this process may run on (its affinity mask), ascending.
std::vector<int> allowed_cpus();

// Sets up the calling (main) thread before any worker starts, so that the workers inherit the
// scheduling policy. With jobs = 1 the calling thread is pinned to the first allowed CPU; with
// more, each worker is to call pin_current_thread(setup.cpus[j]). Throws replan::Error, naming
// `command`, when jobs exceeds the CPUs this process may use.
RealtimeSetup enable_realtime(int jobs, const std::string& command);

// Pins the calling thread to `cpu`; returns "" or why not.
std::string pin_current_thread(int cpu);

}  // namespace replan
