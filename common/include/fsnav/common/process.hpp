#pragma once
// Child processes for the launcher and multi-process tests: spawn with arguments and
// extra environment, signal, wait with a timeout. The destructor never leaves an orphan.
#include <sys/types.h>

#include <chrono>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace fsnav {

struct ProcessSpec {
  std::string program;
  std::vector<std::string> args;
  std::map<std::string, std::string> env;  // added to the parent's environment
  std::string stdout_file;                 // empty: inherit
  std::string stderr_file;                 // empty: inherit; same as stdout_file: merged
};

class Process {
 public:
  // Throws std::runtime_error when the program cannot be started.
  explicit Process(ProcessSpec spec);
  ~Process();
  Process(Process&& other) noexcept;
  Process& operator=(Process&&) = delete;
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;

  pid_t pid() const { return pid_; }
  bool running();
  void signal(int sig);
  // Waits for exit; the exit status (or 128 + signal) or nullopt on timeout.
  std::optional<int> wait(std::chrono::milliseconds timeout);
  // SIGTERM, then SIGKILL after `grace`; returns the exit status.
  int stop(std::chrono::milliseconds grace = std::chrono::milliseconds(3000));
  std::optional<int> exit_status() const { return status_; }

 private:
  ProcessSpec spec_;
  pid_t pid_ = -1;
  std::optional<int> status_;
};

// Absolute path of a file next to the running executable's folder (build/bin/<name>).
std::string sibling_executable(const std::string& name);

}  // namespace fsnav
