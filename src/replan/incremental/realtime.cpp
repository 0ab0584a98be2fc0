#include "replan/incremental/realtime.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include "replan/core/error.hpp"

namespace replan {

namespace {

std::string error_text(int e) { return std::strerror(e); }

std::string cpu_list(const std::vector<int>& cpus) {
  std::ostringstream s;
  for (std::size_t i = 0; i < cpus.size(); ++i) s << (i ? ", " : "") << cpus[i];
  return s.str();
}

// Does the effective capability set hold capability `bit` (/proc/self/status, CapEff)?
bool has_capability(int bit) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind("CapEff:", 0) == 0) {
      try {
        return (std::stoull(line.substr(7), nullptr, 16) >> bit) & 1u;
      } catch (const std::exception&) {
        return false;
      }
    }
  return false;
}

// mlockall(MCL_FUTURE) under a finite RLIMIT_MEMLOCK, without CAP_IPC_LOCK, succeeds and then
// makes every allocation past the limit fail: refused here rather than risked.
std::string lock_memory() {
  constexpr int kCapIpcLock = 14;
  rlimit limit{};
  if (getrlimit(RLIMIT_MEMLOCK, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY &&
      !has_capability(kCapIpcLock))
    return "no (RLIMIT_MEMLOCK is " + std::to_string(limit.rlim_cur / 1024) +
           " KiB and no CAP_IPC_LOCK: locked future memory would make allocations fail)";
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) return "no (" + error_text(errno) + ")";
  return "yes";
}

}  // namespace

std::vector<int> allowed_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cpus;
  if (sched_getaffinity(0, sizeof set, &set) != 0) return cpus;
  for (int c = 0; c < CPU_SETSIZE; ++c)
    if (CPU_ISSET(c, &set)) cpus.push_back(c);
  return cpus;
}

std::string pin_current_thread(int cpu) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  const int e = pthread_setaffinity_np(pthread_self(), sizeof set, &set);
  return e == 0 ? std::string() : error_text(e);
}

RealtimeSetup enable_realtime(int jobs, const std::string& command) {
  RealtimeSetup r;
  const std::vector<int> allowed = allowed_cpus();
  if (jobs < 1) jobs = 1;
  if (allowed.empty()) {
    const int e = errno;
    throw Error(command + ": --realtime: cannot read this process's CPU affinity (" + error_text(e) + ")");
  }
  if (static_cast<std::size_t>(jobs) > allowed.size())
    throw Error(command + ": --realtime pins each job to its own CPU, but --jobs " + std::to_string(jobs) +
                " exceeds the " + std::to_string(allowed.size()) + " CPU" + (allowed.size() > 1 ? "s" : "") +
                " this process may use (" + cpu_list(allowed) + "): use --jobs " +
                std::to_string(allowed.size()) + " or fewer");
  r.cpus.assign(allowed.begin(), allowed.begin() + jobs);
  std::ostringstream d;
  d << "realtime: ";
  if (jobs == 1) {
    const std::string why = pin_current_thread(r.cpus[0]);
    r.pinned = why.empty();
    d << (r.pinned ? "pinned to CPU " + std::to_string(r.cpus[0])
                   : "pinning to CPU " + std::to_string(r.cpus[0]) + ": no (" + why + ")");
  } else {
    r.pinned = true;  // each worker pins itself to a CPU it is allowed
    d << jobs << " workers pinned to CPUs " << cpu_list(r.cpus);
  }
  sched_param param{};
  param.sched_priority = kRealtimePriority;
  // Linux: the calling thread; the threads it starts afterwards inherit the policy.
  r.fifo = sched_setscheduler(0, SCHED_FIFO, &param) == 0;
  const std::string fifo = r.fifo ? "yes" : "no (" + error_text(errno) + ")";
  d << "; SCHED_FIFO priority " << kRealtimePriority << ": " << fifo;
  const std::string locked = lock_memory();
  r.locked = locked == "yes";
  d << "; mlockall: " << locked;
  r.description = d.str();
  return r;
}

}  // namespace replan
