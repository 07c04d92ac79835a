#pragma once
// CPU time of the stack's services, from /proc: bench_stack samples every process under the
// fsnav-eval it started and keeps, per process, the last utime + stime it saw.
#include <sys/types.h>

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fsnav::bench {

// The fields of /proc/<pid>/stat that bench_stack reads.
struct ProcStat {
  pid_t pid = 0;
  std::string comm;  // at most 15 characters: "verification_ga"
  pid_t ppid = 0;
  unsigned long long cpu_ticks = 0;   // utime + stime, in clock ticks
  unsigned long long start_ticks = 0; // since boot: with the pid, names one process
};

// Parses one stat line; nullopt when it is not one (the comm may hold spaces and parentheses:
// it ends at the last ')').
std::optional<ProcStat> parse_proc_stat(const std::string& line);

// The six services by their short names in the output (sim, base, memory, gate, delib, proxy).
struct ServiceName {
  const char* program;  // as started (its comm is the first 15 characters)
  const char* label;
};
inline constexpr ServiceName kServices[] = {{"sim_bridge", "sim"},           {"reactive_base", "base"},
                                            {"memory_store", "memory"},      {"verification_gate", "gate"},
                                            {"deliberator", "delib"},        {"vlm_proxy", "proxy"}};
// The label of the service whose program a comm names, or nullptr.
const char* service_label(const std::string& comm);

// Watches the processes below some roots (the shards' fsnav-eval): each sample reads every
// process in /proc once.
class ServiceCpuSampler {
 public:
  explicit ServiceCpuSampler(std::vector<pid_t> roots) : roots_(std::move(roots)) {}
  // Returns how many services are alive below the roots.
  int sample();
  // Milliseconds of CPU per service label over everything sampled.
  std::map<std::string, double> cpu_ms() const;

 private:
  std::vector<pid_t> roots_;
  struct Seen {
    std::string label;
    unsigned long long cpu_ticks = 0;
  };
  std::map<std::pair<pid_t, unsigned long long>, Seen> seen_;  // by pid and start time
};

}  // namespace fsnav::bench
