#include "fsnav/common/service.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <thread>

#include "fsnav/common/log.hpp"
#include "fsnav/common/shutdown.hpp"

namespace fsnav {

namespace {
std::string parse_host_port(const std::string& text) {
  const size_t colon = text.rfind(':');
  const std::string port = colon == std::string::npos ? "" : text.substr(colon + 1);
  const bool digits = !port.empty() && port.size() <= 5 && std::all_of(port.begin(), port.end(), ::isdigit);
  if (colon == 0 || !digits || std::stoi(port) > 65535) {
    throw CommandLineError("--vlm-address '" + text + "': allowed values are HOST:PORT, e.g. 127.0.0.1:50051");
  }
  return text;
}

std::vector<Flag> service_flags(const std::vector<Flag>& own_flags) {
  std::vector<Flag> flags = standard_service_flags();
  flags.insert(flags.end(), own_flags.begin(), own_flags.end());
  return flags;
}
}  // namespace

const std::vector<Flag>& standard_service_flags() {
  static const std::vector<Flag> flags{
      {"--domain", "N", "DDS domain, 0-230 (default 0); parallel stacks take different domains"},
      {"--config-dir", "DIR", "the configuration folder (default config)"},
      {"--log-level", "LEVEL", "trace, debug, info (default), warn, error or off", log::kLevels},
      {"--log-dir", "DIR", "also log to DIR/<service>.log (default: stderr only)"},
      {"--vlm-address", "HOST:PORT", "the stack's vlm_proxy, over the config files' address"},
  };
  return flags;
}

ServiceOptions parse_service_args(const std::string& name, int argc, char** argv, const std::vector<Flag>& own_flags) {
  ServiceOptions options;
  options.name = name;
  options.command_line = CommandLine::parse(service_flags(own_flags), argc, argv);
  const CommandLine& line = options.command_line;
  // Cyclone maps domain d to port 7400 + 250·d; 0..230 keeps ports below 65536.
  if (auto domain = line.integer("--domain", 0, 230)) options.domain = static_cast<int>(*domain);
  options.config_dir = line.value_or("--config-dir", options.config_dir);
  options.log_level = line.value_or("--log-level", options.log_level);
  options.log_dir = line.value_or("--log-dir", options.log_dir);
  if (auto address = line.value("--vlm-address")) options.vlm_address = parse_host_port(*address);
  return options;
}

ServiceNode::ServiceNode(ServiceOptions options)
    : options_(std::move(options)),
      participant_(options_.domain, options_.name),
      peers_(
          participant_, [](const dds::Peer& p) { spdlog::info("peer joined: {}", p.service); },
          [](const dds::Peer& p) { spdlog::warn("peer left: {}", p.service); }) {
  spdlog::info("{} started: pid {}, DDS domain {}, config {}", options_.name, getpid(), options_.domain,
               options_.config_dir);
}

void ServiceNode::poll_peers() {
  peers_.poll();
  const auto present = peers_.services();
  size_t others = 0;
  for (const auto& service : kServiceNames) {
    if (service != options_.name && std::count(present.begin(), present.end(), service)) ++others;
  }
  const bool all = others + 1 == kServiceNames.size();
  if (all && !all_present_logged_) spdlog::info("sees all {} other services", others);
  all_present_logged_ = all;
}

void ServiceNode::run(const std::function<void()>& tick) {
  while (!ShutdownSignal::requested()) {
    poll_peers();
    tick();
  }
  spdlog::info("{} stopping on signal", options_.name);
}

int run_service(const std::string& name, const ServiceUsage& usage, int argc, char** argv,
                const std::function<void(ServiceNode&)>& body) {
  ServiceOptions options;
  try {
    options = parse_service_args(name, argc, argv, usage.flags);
  } catch (const CommandLineError& e) {
    std::cerr << name << ": " << e.what() << "\n(" << name << " --help prints the usage)\n";
    return kUsageExitStatus;
  }
  if (options.command_line.help()) {
    std::cout << usage_text(name, service_flags(usage.flags), usage.notes);
    return 0;
  }
  if (usage.tool_mode) {
    if (auto code = usage.tool_mode(options.command_line)) return *code;
  }
  ShutdownSignal::install();
  try {
    std::string log_file;
    if (!options.log_dir.empty()) {
      std::filesystem::create_directories(options.log_dir);
      log_file = options.log_dir + "/" + name + ".log";
    }
    log::init(name, options.log_level, log_file);
    ServiceNode node(std::move(options));
    body(node);
    return 0;
  } catch (const std::exception& e) {
    spdlog::error("{}: {}", name, e.what());
    return 1;
  }
}

int run_service(const std::string& name, int argc, char** argv, const std::function<void(ServiceNode&)>& body) {
  return run_service(name, ServiceUsage{}, argc, argv, body);
}

}  // namespace fsnav
