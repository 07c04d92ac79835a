#pragma once
// What every fsnav service main() shares: the standard command line, logging, the
// domain participant, peer presence and the shutdown-aware loop.
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "fsnav/common/dds/participant.hpp"
#include "fsnav/common/dds/peer_monitor.hpp"

namespace fsnav {

// The six processes of DESIGN.md §1.
inline const std::vector<std::string> kServiceNames{"sim_bridge",        "reactive_base", "memory_store",
                                                    "verification_gate", "deliberator",   "vlm_proxy"};

struct ServiceOptions {
  std::string name;
  int domain = 0;
  std::string config_dir = "config";
  std::string log_level = "info";
  std::string log_dir;              // empty: stderr only
  // HOST:PORT of this stack's vlm_proxy (it listens there; the gate and the deliberator call
  // it), overriding the config files; empty: theirs. Lets two stacks share one machine.
  std::string vlm_address;
  std::vector<std::string> extra;   // service-specific arguments, in order
};

// Parses --domain N, --config-dir DIR, --log-level L, --log-dir DIR, --vlm-address HOST:PORT;
// everything else goes to `extra`. Throws std::invalid_argument with the offending flag and what is allowed.
ServiceOptions parse_service_args(const std::string& name, int argc, char** argv);

class ServiceNode {
 public:
  explicit ServiceNode(ServiceOptions options);

  dds::Participant& participant() { return participant_; }
  const ServiceOptions& options() const { return options_; }
  std::string config_path(const std::string& file) const { return options_.config_dir + "/" + file; }

  // Logs peers that joined or left, and once when all other services are present.
  void poll_peers();
  std::vector<std::string> peers() const { return peers_.services(); }

  // Calls `tick` until SIGINT/SIGTERM; `tick` should block for at most `period`.
  void run(const std::function<void()>& tick);

 private:
  ServiceOptions options_;
  dds::Participant participant_;
  dds::PeerMonitor peers_;
  bool all_present_logged_ = false;
};

// Wraps a service main: catches startup errors, logs them and returns exit code 1.
int run_service(const std::string& name, int argc, char** argv, const std::function<void(ServiceNode&)>& body);

}  // namespace fsnav
