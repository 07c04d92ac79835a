#pragma once
// What every fsnav service main() shares: the standard command line, logging, the
// domain participant, peer presence and the shutdown-aware loop.
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fsnav/common/command_line.hpp"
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
  CommandLine command_line;         // every flag given: the service reads its own flags here
};

// The flags every service takes: --domain N, --config-dir DIR, --log-level LEVEL, --log-dir DIR,
// --vlm-address HOST:PORT.
const std::vector<Flag>& standard_service_flags();

// Parses the standard flags and the service's `own_flags`. Throws CommandLineError (a
// std::invalid_argument) naming an unknown flag, a missing value or a stray argument with the
// flags allowed, or a bad value with what is allowed.
ServiceOptions parse_service_args(const std::string& name, int argc, char** argv,
                                  const std::vector<Flag>& own_flags = {});

// What a service's command line takes beyond the standard flags, and what its --help adds.
struct ServiceUsage {
  std::vector<Flag> flags;  // the service's own flags
  std::string notes;        // printed after the flags
  // A mode that runs instead of the service (sim_bridge --check FILE): called once the
  // command line is parsed, before logging or DDS start. An exit code ends the process with
  // it; nullopt starts the service. Empty: the executable has no such mode.
  std::function<std::optional<int>(const CommandLine&)> tool_mode;
};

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

// Wraps a service main. --help (-h) prints the usage to stdout and returns 0; a command line
// that cannot be run is printed to stderr and returns 2; both before anything starts. Then
// `usage.tool_mode`, if any. Otherwise it runs `body` and catches startup errors, logs them
// and returns exit code 1.
int run_service(const std::string& name, const ServiceUsage& usage, int argc, char** argv,
                const std::function<void(ServiceNode&)>& body);
// A service with the standard flags only.
int run_service(const std::string& name, int argc, char** argv, const std::function<void(ServiceNode&)>& body);

}  // namespace fsnav
