// vlm_proxy: the gRPC service in front of the VLM backends (DESIGN.md §1). Wires the
// configuration, the sim's oracle over DDS and SIGHUP to the logic in fsnav_vlm.
//   vlm_proxy [--domain N] [--config-dir DIR] [--listen HOST:PORT] [--port-file FILE] [--backend NAME]
#include <algorithm>
#include <csignal>
#include <ctime>
#include <fstream>
#include <spdlog/spdlog.h>

#include "fsnav/common/clock.hpp"
#include "fsnav/common/service.hpp"
#include "fsnav/vlm/admin.hpp"
#include "fsnav/vlm/oracle.hpp"
#include "fsnav/vlm/server.hpp"

namespace {

struct ProxyFlags {
  std::string listen;     // overrides the config's listen address
  std::string port_file;  // the bound port is written here (for port 0)
  std::string backend;    // overrides the config's backend (deployments choose it by environment)
};

ProxyFlags parse_flags(const std::vector<std::string>& extra) {
  ProxyFlags flags;
  for (size_t i = 0; i < extra.size(); ++i) {
    const bool has_value = i + 1 < extra.size();
    if (extra[i] == "--listen" && has_value) flags.listen = extra[++i];
    else if (extra[i] == "--port-file" && has_value) flags.port_file = extra[++i];
    else if (extra[i] == "--backend" && has_value) flags.backend = extra[++i];
    else throw std::invalid_argument("unknown argument '" + extra[i] +
                                     "' (allowed: --listen HOST:PORT, --port-file FILE, --backend NAME)");
  }
  return flags;
}

// True when SIGHUP arrived within `timeout` (SIGHUP is blocked in every thread).
bool sighup_within(std::chrono::milliseconds timeout) {
  sigset_t hup;
  sigemptyset(&hup);
  sigaddset(&hup, SIGHUP);
  const timespec wait{0, static_cast<long>(timeout.count()) * 1000000L};
  return sigtimedwait(&hup, nullptr, &wait) == SIGHUP;
}

void serve(fsnav::ServiceNode& node) {
  using namespace fsnav::vlm;
  const ProxyFlags flags = parse_flags(node.options().extra);
  ProxySettings settings = ProxySettings::load(node.config_path("vlm_proxy.yaml"));
  if (!node.options().vlm_address.empty()) settings.listen = node.options().vlm_address;
  if (!flags.listen.empty()) settings.listen = flags.listen;
  if (!flags.backend.empty()) {
    if (std::find(kBackendNames.begin(), kBackendNames.end(), flags.backend) == kBackendNames.end()) {
      std::string allowed;
      for (const auto& name : kBackendNames) allowed += (allowed.empty() ? "" : ", ") + name;
      throw std::invalid_argument("--backend '" + flags.backend + "': allowed values are " + allowed);
    }
    settings.backend = flags.backend;
  }
  if (ensure_token_file(settings.admin_token_file)) spdlog::info("created admin token file {}", settings.admin_token_file);

  const BackendDeps deps{std::make_shared<DdsOracle>(node.participant(), "vlm_proxy"), settings.base_dir};
  fsnav::WallClock clock;
  VlmProxy proxy({settings.limits, settings.breaker, settings.latency_bounds_s, settings.record_path},
                 make_backend(settings.backend, settings.backend_settings(settings.backend), deps), clock);
  ProxyAdmin admin(proxy, settings, deps);
  VlmServer server(proxy, admin, settings.listen, settings.default_deadline_s);
  if (!flags.port_file.empty()) std::ofstream(flags.port_file) << server.port() << '\n';
  spdlog::info("backend {}; budgets {} calls / {} image calls per run, gate {}, floor {}", proxy.backend_name(),
               settings.limits.deliberation_calls, settings.limits.deliberation_image_calls,
               settings.limits.gate_calls, settings.limits.floor_calls);

  node.run([&] {
    if (!sighup_within(std::chrono::milliseconds(100))) return;
    const AdminOutcome outcome = admin.reload();
    spdlog::info("SIGHUP reload: {} ({})", outcome.ok ? "ok" : "failed", outcome.message);
  });
  server.shutdown();
}

}  // namespace

int main(int argc, char** argv) {
  // Block SIGHUP before any thread exists so every thread inherits the mask and the
  // main loop alone takes it with sigtimedwait.
  sigset_t hup;
  sigemptyset(&hup);
  sigaddset(&hup, SIGHUP);
  pthread_sigmask(SIG_BLOCK, &hup, nullptr);
  return fsnav::run_service("vlm_proxy", argc, argv, serve);
}
