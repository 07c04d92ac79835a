// vlm_proxy: the gRPC service in front of the VLM backends (DESIGN.md §1). Wires the
// command line, the configuration, the sim's oracle over DDS and SIGHUP to the logic in fsnav_vlm_proxy.
#include <spdlog/spdlog.h>

#include <chrono>
#include <csignal>
#include <ctime>
#include <fstream>

#include "fsnav/common/clock.hpp"
#include "fsnav/common/service.hpp"
#include "fsnav/vlm_proxy/admin.hpp"
#include "fsnav/vlm_proxy/oracle.hpp"
#include "fsnav/vlm_proxy/proxy_settings.hpp"
#include "fsnav/vlm_proxy/server.hpp"

namespace {

// True when SIGHUP arrived within `timeout` (SIGHUP is blocked in every thread).
bool sighup_within(std::chrono::milliseconds timeout) {
  sigset_t hup;
  sigemptyset(&hup);
  sigaddset(&hup, SIGHUP);
  const timespec wait{0, static_cast<long>(timeout.count()) * 1000000L};
  return sigtimedwait(&hup, nullptr, &wait) == SIGHUP;
}

void serve(fsnav::ServiceNode& node) {
  using namespace fsnav::vlm_proxy;
  const fsnav::CommandLine& flags = node.options().command_line;
  ProxySettings settings = ProxySettings::load(node.config_path("vlm_proxy.yaml"));
  if (!node.options().vlm_address.empty()) settings.listen = node.options().vlm_address;
  // An empty --listen leaves the address as it was; the parser allows only named backends.
  if (auto listen = flags.value("--listen"); listen && !listen->empty()) settings.listen = *listen;
  if (auto backend = flags.value("--backend")) settings.backend = *backend;
  if (ensure_token_file(settings.admin_token_file)) {
    spdlog::info("created admin token file {}", settings.admin_token_file);
  }

  const BackendDeps deps{std::make_shared<DdsOracle>(node.participant(), "vlm_proxy"), settings.base_dir};
  fsnav::WallClock clock;
  VlmProxy proxy({settings.limits, settings.breaker, settings.latency_bounds_s, settings.record_path},
                 make_backend(settings.backend, settings.backend_settings(settings.backend), deps), clock);
  ProxyAdmin admin(proxy, settings, deps);
  VlmServer server(proxy, admin, settings.listen, settings.default_deadline_s);
  if (auto port_file = flags.value("--port-file"); port_file && !port_file->empty()) {
    std::ofstream(*port_file) << server.port() << '\n';
  }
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
  const fsnav::ServiceUsage usage{
      {{"--listen", "HOST:PORT", "listen here, over the config and --vlm-address; port 0 picks one"},
       {"--port-file", "FILE", "write the bound port to FILE (for port 0)"},
       {"--backend", "NAME", "the backend, over the config's", fsnav::vlm_proxy::kBackendNames}},
      "Reads vlm_proxy.yaml of the --config-dir; SIGHUP reloads it."};
  return fsnav::run_service("vlm_proxy", usage, argc, argv, serve);
}
