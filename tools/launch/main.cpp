// fsnav-launch: the whole stack on one machine, without Docker.
#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <thread>

#include "fsnav/common/command_line.hpp"
#include "fsnav/common/domain_claim.hpp"
#include "fsnav/common/log.hpp"
#include "fsnav/common/service.hpp"
#include "fsnav/common/shutdown.hpp"
#include "fsnav/launch/launcher.hpp"

namespace {

const fsnav::Tool kLaunch{
    .name = "fsnav-launch",
    .commands = {{.flags = {{"--domain", "N", "DDS domain, 0-230 (default 0); one stack per domain"},
                            {"--config-dir", "DIR", "the services' configuration folder (default config)"},
                            {"--log-dir", "DIR", "the services' logs and raw stderr (default logs)"},
                            {"--bin-dir", "DIR", "the service executables (default: beside fsnav-launch)"},
                            {"--lock-dir", "DIR", "where domains are claimed (default cache/domains)"},
                            {"--only", "SVC1,SVC2", "start only these services (default: all six)"},
                            {"--no-restart", "", "leave a service that exits stopped"}},
                  .passed_on = "SERVICE_ARGS"}},
    .notes = "SERVICE_ARGS, after --, are appended to every service's command line.\n"
             "exit status: 0 stopped cleanly, 1 a service did not, or the domain is taken, 2 a usage error "
             "(the launcher's, or a service refusing SERVICE_ARGS)",
};

// A name of --only's list, refused unless it is one of the six services.
std::string known_service(const std::string& name) {
  const auto& known = fsnav::kServiceNames;
  if (std::find(known.begin(), known.end(), name) != known.end()) return name;
  std::string allowed;
  for (const auto& service : known) allowed += (allowed.empty() ? "" : ", ") + service;
  throw fsnav::CommandLineError("--only: unknown service '" + name + "'; allowed services: " + allowed);
}

fsnav::launch::LaunchOptions launch_options(const fsnav::CommandLine& line) {
  fsnav::launch::LaunchOptions options;
  options.domain = static_cast<int>(line.integer("--domain", 0, 230).value_or(options.domain));
  options.config_dir = line.value_or("--config-dir", options.config_dir);
  options.log_dir = line.value_or("--log-dir", options.log_dir);
  options.bin_dir = line.value_or("--bin-dir", options.bin_dir);
  options.restart = !line.has("--no-restart");
  if (const auto list = line.value("--only")) {
    for (size_t pos = 0; pos <= list->size();) {
      const size_t comma = std::min(list->find(',', pos), list->size());
      options.services.push_back(known_service(list->substr(pos, comma - pos)));
      pos = comma + 1;
    }
  }
  options.service_args = line.passed_on();
  return options;
}

int launch(const fsnav::launch::LaunchOptions& options, const std::string& lock_dir) {
  fsnav::ShutdownSignal::install();
  fsnav::log::init("fsnav-launch", "info");
  fsnav::launch::Launcher launcher(options);
  // One stack per domain: held until this process ends; refused while another stack is there.
  ::setenv("CYCLONEDDS_URI", launcher.dds_uri().c_str(), 1);
  auto claim = fsnav::DomainClaim::claim(lock_dir, options.domain, std::chrono::seconds(1));
  if (!claim) {
    std::cerr << "fsnav-launch: " << claim.error() << "\n";
    return 1;
  }
  launcher.start_all();
  while (!fsnav::ShutdownSignal::requested()) {
    launcher.supervise();
    if (launcher.any_refused()) {
      launcher.stop_all();
      return fsnav::kUsageExitStatus;  // the arguments after `--` are the stack's; fix them and launch again
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  spdlog::info("stopping all services");
  return launcher.stop_all() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  return fsnav::run_tool(kLaunch, argc, argv, [](const fsnav::CommandLine& line) {
    // cache/domains: fsnav-eval's domains.lock_dir in config/eval.yaml.
    return launch(launch_options(line), line.value_or("--lock-dir", "cache/domains"));
  });
}
