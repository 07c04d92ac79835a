#include "fsnav/common/service.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "fsnav/common/log.hpp"
#include "fsnav/common/shutdown.hpp"

namespace fsnav {

namespace {
std::string value_of(int& i, int argc, char** argv) {
  const std::string flag = argv[i];
  if (i + 1 >= argc) throw std::invalid_argument(flag + " needs a value");
  return argv[++i];
}

int parse_domain(const std::string& text) {
  size_t used = 0;
  int domain = -1;
  try {
    domain = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  // Cyclone maps domain d to port 7400 + 250·d; 0..230 keeps ports below 65536.
  if (used != text.size() || domain < 0 || domain > 230) {
    throw std::invalid_argument("--domain '" + text + "': allowed values are integers in [0, 230]");
  }
  return domain;
}

std::string parse_host_port(const std::string& text) {
  const size_t colon = text.rfind(':');
  const std::string port = colon == std::string::npos ? "" : text.substr(colon + 1);
  const bool digits = !port.empty() && port.size() <= 5 && std::all_of(port.begin(), port.end(), ::isdigit);
  if (colon == 0 || !digits || std::stoi(port) > 65535) {
    throw std::invalid_argument("--vlm-address '" + text + "': allowed values are HOST:PORT, e.g. 127.0.0.1:50051");
  }
  return text;
}
}  // namespace

ServiceOptions parse_service_args(const std::string& name, int argc, char** argv) {
  ServiceOptions options;
  options.name = name;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--domain")
      options.domain = parse_domain(value_of(i, argc, argv));
    else if (arg == "--config-dir")
      options.config_dir = value_of(i, argc, argv);
    else if (arg == "--log-level")
      options.log_level = value_of(i, argc, argv);
    else if (arg == "--log-dir")
      options.log_dir = value_of(i, argc, argv);
    else if (arg == "--vlm-address")
      options.vlm_address = parse_host_port(value_of(i, argc, argv));
    else
      options.extra.push_back(arg);
  }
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

int run_service(const std::string& name, int argc, char** argv, const std::function<void(ServiceNode&)>& body) {
  ShutdownSignal::install();
  try {
    ServiceOptions options = parse_service_args(name, argc, argv);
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

}  // namespace fsnav
