#include "fsnav/launch/launcher.hpp"

#include <spdlog/spdlog.h>

#include <csignal>
#include <filesystem>

#include "fsnav/common/service.hpp"

namespace fsnav::launch {

Launcher::Launcher(LaunchOptions options) : options_(std::move(options)) {
  if (options_.services.empty()) options_.services = kServiceNames;
  if (options_.bin_dir.empty())
    options_.bin_dir = std::filesystem::path(sibling_executable("x")).parent_path().string();
  std::filesystem::create_directories(options_.log_dir);
  for (const auto& service : options_.services) children_.push_back(Child{service, nullptr});
}

Launcher::~Launcher() { stop_all(std::chrono::milliseconds(2000)); }

std::string Launcher::dds_uri() const {
  return "file://" + std::filesystem::absolute(options_.config_dir + "/cyclonedds.xml").lexically_normal().string();
}

void Launcher::start(Child& child) {
  ProcessSpec spec;
  spec.program = options_.bin_dir + "/" + child.service;
  spec.args = {"--domain", std::to_string(options_.domain), "--config-dir", options_.config_dir,
               "--log-dir", options_.log_dir};
  spec.args.insert(spec.args.end(), options_.service_args.begin(), options_.service_args.end());
  spec.env["CYCLONEDDS_URI"] = dds_uri();
  // The service writes its own log file; stderr keeps crash output (aborts, sanitizers).
  spec.stdout_file = spec.stderr_file = options_.log_dir + "/" + child.service + ".stderr";
  child.process = std::make_unique<Process>(spec);
  spdlog::info("started {} (pid {})", child.service, child.process->pid());
}

void Launcher::start_all() {
  spdlog::info("launching {} services on DDS domain {}; logs in {}", children_.size(), options_.domain,
               std::filesystem::absolute(options_.log_dir).string());
  for (auto& child : children_) start(child);
}

void Launcher::supervise() {
  const auto now = std::chrono::steady_clock::now();
  for (auto& child : children_) {
    if (!child.process) continue;
    if (child.process->running()) continue;
    if (child.restart_at == std::chrono::steady_clock::time_point{}) {
      const int status = child.process->exit_status().value_or(-1);
      if (!options_.restart) {
        spdlog::warn("{} exited with status {}; restart is off", child.service, status);
        child.process.reset();
        continue;
      }
      if (status == kUsageExitStatus) {
        spdlog::error("{} refused its command line (status {}, its log says why); not restarted", child.service,
                      status);
        ++refused_;
        child.process.reset();
        continue;
      }
      const auto backoff = std::min(options_.max_backoff, std::chrono::milliseconds(500) * (1 << std::min(child.restarts, 6)));
      child.restart_at = now + backoff;
      spdlog::warn("{} exited with status {}; restarting in {} ms", child.service, status, backoff.count());
    } else if (now >= child.restart_at) {
      ++child.restarts;
      child.restart_at = {};
      start(child);
    }
  }
}

bool Launcher::stop_all(std::chrono::milliseconds grace) {
  bool clean = true;
  for (auto& child : children_)
    if (child.process) child.process->signal(SIGTERM);
  for (auto& child : children_) {
    if (!child.process) continue;
    const int status = child.process->stop(grace);
    // Killed by the SIGTERM just sent is a stop as asked: a service still starting up has not
    // installed its handler yet (seen on a loaded machine: vlm_proxy, status 143).
    if (status != 0 && status != 128 + SIGTERM) clean = false;
    spdlog::info("{} stopped (status {})", child.service, status);
    child.process.reset();
  }
  return clean;
}

pid_t Launcher::pid_of(const std::string& service) const {
  for (const auto& child : children_)
    if (child.service == service && child.process) return child.process->pid();
  return -1;
}

}  // namespace fsnav::launch
