// fsnav-launch: the whole stack on one machine, without Docker.
#include <cstdlib>
#include <iostream>
#include <thread>

#include "fsnav/common/command_line.hpp"
#include "fsnav/common/domain_claim.hpp"
#include "fsnav/common/log.hpp"
#include "fsnav/common/shutdown.hpp"
#include "launcher.hpp"

namespace {
void usage() {
  std::cerr << "usage: fsnav-launch [--domain N] [--config-dir DIR] [--log-dir DIR] [--bin-dir DIR]\n"
               "                    [--lock-dir DIR] [--only svc1,svc2] [--no-restart] [-- service args...]\n";
}
}  // namespace

int main(int argc, char** argv) {
  fsnav::ShutdownSignal::install();
  fsnav::log::init("fsnav-launch", "info");
  fsnav::launch::LaunchOptions options;
  std::string lock_dir = "cache/domains";  // fsnav-eval's domains.lock_dir in config/eval.yaml
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(arg + " needs a value");
      return argv[++i];
    };
    try {
      if (arg == "--domain") options.domain = std::stoi(next());
      else if (arg == "--config-dir") options.config_dir = next();
      else if (arg == "--log-dir") options.log_dir = next();
      else if (arg == "--bin-dir") options.bin_dir = next();
      else if (arg == "--lock-dir") lock_dir = next();
      else if (arg == "--no-restart") options.restart = false;
      else if (arg == "--only") {
        std::string list = next();
        for (size_t pos = 0; pos <= list.size();) {
          const size_t comma = std::min(list.find(',', pos), list.size());
          options.services.push_back(list.substr(pos, comma - pos));
          pos = comma + 1;
        }
      } else if (arg == "--") {
        options.service_args.assign(argv + i + 1, argv + argc);
        break;
      } else {
        usage();
        return 2;
      }
    } catch (const std::exception& e) {
      std::cerr << "fsnav-launch: " << e.what() << "\n";
      return 2;
    }
  }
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
