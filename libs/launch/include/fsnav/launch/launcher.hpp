#pragma once
// Starts fsnav services as child processes on one machine, restarts a crashed one with
// back-off, and stops them all in order on request.
#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "fsnav/common/process.hpp"

namespace fsnav::launch {

struct LaunchOptions {
  int domain = 0;
  std::string config_dir = "config";
  std::string log_dir = "logs";
  std::string bin_dir;                 // empty: next to this executable
  std::vector<std::string> services;   // empty: all six
  std::vector<std::string> service_args;  // appended to every service's command line
  bool restart = true;
  std::chrono::milliseconds max_backoff{30000};
};

class Launcher {
 public:
  explicit Launcher(LaunchOptions options);
  ~Launcher();

  void start_all();
  // Restarts services that exited, each after its own back-off; call it periodically.
  void supervise();
  // SIGTERM to all, SIGKILL after `grace`; true when every service exited 0.
  bool stop_all(std::chrono::milliseconds grace = std::chrono::milliseconds(5000));
  // A service exited with kUsageExitStatus: it will not run with these arguments, and the
  // stack is incomplete until they are fixed.
  bool any_refused() const { return refused_ > 0; }

  pid_t pid_of(const std::string& service) const;
  const LaunchOptions& options() const { return options_; }
  // The CYCLONEDDS_URI the children get.
  std::string dds_uri() const;

 private:
  struct Child {
    std::string service;
    std::unique_ptr<Process> process;
    int restarts = 0;
    std::chrono::steady_clock::time_point restart_at{};
  };
  void start(Child& child);

  LaunchOptions options_;
  std::vector<Child> children_;
  int refused_ = 0;  // services that refused their command line
};

}  // namespace fsnav::launch
