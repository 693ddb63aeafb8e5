#include "apps/common/realtime_policy.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <pthread.h>
#include <sched.h>
#include <stdexcept>
#include <sys/mman.h>
#include <sys/resource.h>
#include <unistd.h>

#include "apps/common/cli.hpp"

namespace uvms::apps {
namespace {

/// Touched once after mlockall so that the control thread's stack growth
/// does not page-fault in the tick (MCL_FUTURE locks pages once they exist).
constexpr std::size_t kPrefaultStackBytes = 256 * 1024;

std::string limitText(rlim_t value) {
  return value == RLIM_INFINITY ? std::string("unlimited") : std::to_string(value);
}

rlim_t softLimit(int resource) {
  rlimit limit{};
  return getrlimit(resource, &limit) == 0 ? limit.rlim_cur : 0;
}

std::string cpuListText(const std::vector<int>& cpus) {
  std::string text;
  for (const int cpu : cpus) {
    text += (text.empty() ? "" : ",") + std::to_string(cpu);
  }
  return text;
}

std::runtime_error callError(const std::string& call, int error, const std::string& advice) {
  return std::runtime_error(call + ": " + std::strerror(error) + (advice.empty() ? "" : ": ") +
                            advice);
}

void checkPriority(int priority) {
  const int lowest = sched_get_priority_min(SCHED_FIFO);
  const int highest = sched_get_priority_max(SCHED_FIFO);
  if (priority != 0 && (priority < lowest || priority > highest)) {
    throw UsageError("real-time priority " + std::to_string(priority) + ": out of range [" +
                     std::to_string(lowest) + ", " + std::to_string(highest) +
                     "] of SCHED_FIFO (0 = SCHED_OTHER)");
  }
}

bool isDigits(const std::string& text) {
  return !text.empty() && std::all_of(text.begin(), text.end(),
                                      [](unsigned char c) { return std::isdigit(c) != 0; });
}

/// A decimal integer made of digits only; UsageError naming `what`.
int parseCount(const std::string& text, const std::string& what) {
  if (!isDigits(text)) {
    throw UsageError(what + " '" + text + "': not a non-negative integer");
  }
  const std::size_t first = std::min(text.find_first_not_of('0'), text.size() - 1);
  if (text.size() - first > 9) {
    throw UsageError(what + " '" + text + "': too large");
  }
  return std::stoi(text.substr(first));
}

/// One entry of a CPU list, "N" or "A-B", appended to `cpus`.
void parseCpuItem(const std::string& item, const std::string& what, std::vector<int>& cpus) {
  const std::size_t dash = item.find('-');
  const std::string low = item.substr(0, dash);
  const std::string high = dash == std::string::npos ? low : item.substr(dash + 1);
  if (!isDigits(low) || !isDigits(high)) {
    throw UsageError(what + ": '" + item + "' is not a CPU number or a range A-B");
  }
  const int first = parseCount(low, what + ": CPU");
  const int last = parseCount(high, what + ": CPU");
  if (last >= CPU_SETSIZE) {
    throw UsageError(what + ": CPU " + std::to_string(last) + " is out of range [0, " +
                     std::to_string(CPU_SETSIZE - 1) + "]");
  }
  if (last < first) {
    throw UsageError(what + ": range '" + item + "' ends before it starts");
  }
  for (int cpu = first; cpu <= last; ++cpu) {
    if (std::find(cpus.begin(), cpus.end(), cpu) != cpus.end()) {
      throw UsageError(what + ": CPU " + std::to_string(cpu) + " listed twice");
    }
    cpus.push_back(cpu);
  }
}

void setAffinity(const std::vector<int>& cpus) {
  const long configured = sysconf(_SC_NPROCESSORS_CONF);
  cpu_set_t wanted;
  CPU_ZERO(&wanted);
  for (const int cpu : cpus) {
    if (cpu < 0 || cpu >= CPU_SETSIZE || (configured > 0 && cpu >= configured)) {
      throw std::runtime_error(
          "pthread_setaffinity_np(CPUs " + cpuListText(cpus) + "): CPU " + std::to_string(cpu) +
          " does not exist" +
          (configured > 0 ? " (this machine has CPUs 0-" + std::to_string(configured - 1) + ")"
                          : std::string()));
    }
    CPU_SET(cpu, &wanted);
  }
  const std::string call = "pthread_setaffinity_np(CPUs " + cpuListText(cpus) + ")";
  if (const int error = pthread_setaffinity_np(pthread_self(), sizeof(wanted), &wanted)) {
    throw callError(call, error,
                    error == EINVAL ? "none of them is online and in the process's cpuset "
                                      "(systemd AllowedCPUs=/CPUAffinity=, docker --cpuset-cpus)"
                                    : "");
  }
  // The kernel silently drops CPUs outside the cpuset when some remain: read
  // back and refuse a thread pinned to fewer CPUs than asked for.
  cpu_set_t effective;
  CPU_ZERO(&effective);
  if (const int error = pthread_getaffinity_np(pthread_self(), sizeof(effective), &effective)) {
    throw callError("pthread_getaffinity_np", error, "");
  }
  std::vector<int> missing;
  for (const int cpu : cpus) {
    if (!CPU_ISSET(cpu, &effective)) {
      missing.push_back(cpu);
    }
  }
  if (!missing.empty()) {
    throw std::runtime_error(call + ": CPUs " + cpuListText(missing) +
                             " are offline or outside the process's cpuset");
  }
}

void lockMemory() {
  if (mlockall(MCL_CURRENT | MCL_FUTURE) != 0) {
    const int error = errno;
    const std::string limit = limitText(softLimit(RLIMIT_MEMLOCK));
    std::string advice;
    if (error == EPERM) {
      advice = "needs CAP_IPC_LOCK (root) or a nonzero RLIMIT_MEMLOCK (current: " + limit +
               " bytes; systemd: LimitMEMLOCK=infinity)";
    } else if (error == ENOMEM) {
      advice = "the process is larger than RLIMIT_MEMLOCK (current: " + limit +
               " bytes): set LimitMEMLOCK=infinity in the systemd unit (ulimit -l unlimited) "
               "or give it CAP_IPC_LOCK";
    }
    throw callError("mlockall(MCL_CURRENT | MCL_FUTURE)", error, advice);
  }
  // Written through a volatile pointer so that the stores to this dead
  // array are not optimized away.
  unsigned char stack[kPrefaultStackBytes];
  volatile unsigned char* touch = stack;
  for (std::size_t i = 0; i < kPrefaultStackBytes; i += 4096) {
    touch[i] = 0;
  }
}

void setFifo(int priority) {
  sched_param param{};
  param.sched_priority = priority;
  if (const int error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param)) {
    std::string advice;
    if (error == EPERM) {
      advice =
          "SCHED_FIFO needs CAP_SYS_NICE (root) or RLIMIT_RTPRIO >= " + std::to_string(priority) +
          " (current: " + limitText(softLimit(RLIMIT_RTPRIO)) +
          "; systemd: LimitRTPRIO=" + std::to_string(priority) +
          ", or rtprio in /etc/security/limits.conf); with RT group scheduling the "
          "cgroup also needs cpu.rt_runtime_us > 0";
    }
    throw callError("pthread_setschedparam(SCHED_FIFO, priority " + std::to_string(priority) + ")",
                    error, advice);
  }
}

}  // namespace

void applyRealtimePolicy(const RealtimePolicy& policy) {
  checkPriority(policy.fifo_priority);
  // Pinned first, so that the thread never runs at real-time priority on a
  // CPU it was not given; memory locked before the priority is raised, so
  // that faulting the whole process in does not starve the other threads.
  if (!policy.cpus.empty()) {
    setAffinity(policy.cpus);
  }
  if (policy.lock_memory) {
    lockMemory();
  }
  if (policy.fifo_priority != 0) {
    setFifo(policy.fifo_priority);
  }
}

RealtimePolicy parseRealtimePolicy(const std::string& fifo, const std::string& cpus, bool lock) {
  RealtimePolicy policy;
  policy.lock_memory = lock;
  if (!fifo.empty()) {
    policy.fifo_priority = parseCount(fifo, "real-time priority");
    checkPriority(policy.fifo_priority);
  }
  if (cpus.empty()) {
    return policy;
  }
  const std::string what = "CPU list '" + cpus + "'";
  std::size_t begin = 0;
  while (true) {
    const std::size_t end = cpus.find(',', begin);
    const std::string item =
        cpus.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
    if (item.empty()) {
      throw UsageError(what + ": empty entry");
    }
    parseCpuItem(item, what, policy.cpus);
    if (end == std::string::npos) {
      return policy;
    }
    begin = end + 1;
  }
}

std::string toString(const RealtimePolicy& policy) {
  std::string text = policy.fifo_priority == 0
                         ? std::string("SCHED_OTHER")
                         : "SCHED_FIFO " + std::to_string(policy.fifo_priority);
  text += policy.cpus.empty() ? ", any CPU" : ", CPUs " + cpuListText(policy.cpus);
  text += policy.lock_memory ? ", memory locked" : ", memory not locked";
  return text;
}

}  // namespace uvms::apps
