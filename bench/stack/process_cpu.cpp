#include "process_cpu.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

namespace fsnav::bench {

std::optional<ProcStat> parse_proc_stat(const std::string& line) {
  const size_t open = line.find('(');
  const size_t close = line.rfind(')');
  if (open == std::string::npos || close == std::string::npos || close < open) return std::nullopt;
  ProcStat stat;
  char* end = nullptr;
  stat.pid = static_cast<pid_t>(std::strtol(line.c_str(), &end, 10));
  if (end == line.c_str()) return std::nullopt;
  stat.comm = line.substr(open + 1, close - open - 1);
  // After the comm: state (field 3), ppid (4), ..., utime (14), stime (15), ..., starttime (22).
  std::istringstream rest(line.substr(close + 1));
  std::vector<std::string> fields;
  for (std::string field; rest >> field;) fields.push_back(field);
  if (fields.size() < 20) return std::nullopt;
  auto number = [&](size_t field) { return std::strtoull(fields[field - 3].c_str(), nullptr, 10); };
  stat.ppid = static_cast<pid_t>(number(4));
  stat.cpu_ticks = number(14) + number(15);
  stat.start_ticks = number(22);
  return stat;
}

const char* service_label(const std::string& comm) {
  for (const ServiceName& s : kServices)
    if (!comm.empty() && std::string(s.program).substr(0, 15) == comm) return s.label;
  return nullptr;
}

int ServiceCpuSampler::sample() {
  std::map<pid_t, ProcStat> all;
  std::error_code error;
  for (const auto& entry : std::filesystem::directory_iterator("/proc", error)) {
    const std::string name = entry.path().filename().string();
    if (name.empty() || name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream in(entry.path() / "stat");
    std::string line;
    if (!std::getline(in, line)) continue;  // it exited between the listing and the read
    if (auto stat = parse_proc_stat(line)) all[stat->pid] = std::move(*stat);
  }
  // Below a root: follow the parents up (the launcher's children are the services).
  std::set<pid_t> roots(roots_.begin(), roots_.end());
  auto below_root = [&](pid_t pid) {
    for (int depth = 0; depth < 8; ++depth) {
      const auto it = all.find(pid);
      if (it == all.end() || it->second.ppid <= 1) return false;
      if (roots.count(it->second.ppid)) return true;
      pid = it->second.ppid;
    }
    return false;
  };
  int alive = 0;
  for (const auto& [pid, stat] : all) {
    const char* label = service_label(stat.comm);
    if (!label || !below_root(pid)) continue;
    ++alive;
    Seen& seen = seen_[{pid, stat.start_ticks}];
    seen.label = label;
    seen.cpu_ticks = std::max(seen.cpu_ticks, stat.cpu_ticks);
  }
  return alive;
}

std::map<std::string, double> ServiceCpuSampler::cpu_ms() const {
  const double ms_per_tick = 1000.0 / static_cast<double>(::sysconf(_SC_CLK_TCK));
  std::map<std::string, double> out;
  for (const ServiceName& s : kServices) out[s.label] = 0;
  for (const auto& [key, seen] : seen_) out[seen.label] += ms_per_tick * static_cast<double>(seen.cpu_ticks);
  return out;
}

}  // namespace fsnav::bench
