#include "fsnav/common/shutdown.hpp"

#include <atomic>
#include <csignal>

namespace fsnav {

namespace {
// A signal handler can only reach static storage; this flag is the one process-wide state.
std::atomic<bool> shutdown_requested{false};
extern "C" void on_signal(int) { shutdown_requested.store(true); }
}  // namespace

void ShutdownSignal::install() {
  struct sigaction action {};
  action.sa_handler = on_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

bool ShutdownSignal::requested() { return shutdown_requested.load(); }

void ShutdownSignal::request() { shutdown_requested.store(true); }

}  // namespace fsnav
