#include "fsnav/common/process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>
#include <utility>

extern char** environ;

namespace fsnav {

namespace {
void redirect(const std::string& file, int fd) {
  if (file.empty()) return;
  const int out = ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (out < 0) _exit(126);
  ::dup2(out, fd);
  ::close(out);
}

int decode_status(int raw) { return WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw); }
}  // namespace

Process::Process(ProcessSpec spec) : spec_(std::move(spec)) {
  std::vector<std::string> env_strings;
  for (char** e = environ; *e; ++e) {
    const std::string entry = *e;
    const std::string key = entry.substr(0, entry.find('='));
    if (!spec_.env.count(key)) env_strings.push_back(entry);
  }
  for (const auto& [key, value] : spec_.env) env_strings.push_back(key + "=" + value);

  std::vector<char*> argv{const_cast<char*>(spec_.program.c_str())};
  for (auto& a : spec_.args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::vector<char*> envp;
  for (auto& e : env_strings) envp.push_back(const_cast<char*>(e.c_str()));
  envp.push_back(nullptr);

  const pid_t parent = ::getpid();
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error("fork failed: " + std::string(std::strerror(errno)));
  if (pid_ == 0) {
    // Children get their own process group so a terminal's Ctrl-C reaches only the
    // launcher, which then stops them in order.
    ::setpgid(0, 0);
    // A child never outlives the process that started it, even when that one is killed.
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) _exit(125);  // the parent died before prctl took effect
    redirect(spec_.stdout_file, STDOUT_FILENO);
    if (!spec_.stderr_file.empty() && spec_.stderr_file == spec_.stdout_file)
      ::dup2(STDOUT_FILENO, STDERR_FILENO);
    else
      redirect(spec_.stderr_file, STDERR_FILENO);
    ::execve(spec_.program.c_str(), argv.data(), envp.data());
    _exit(127);
  }
}

Process::Process(Process&& other) noexcept
    : spec_(std::move(other.spec_)), pid_(std::exchange(other.pid_, -1)), status_(other.status_) {}

Process::~Process() {
  if (pid_ > 0 && !status_) stop(std::chrono::milliseconds(2000));
}

bool Process::running() {
  if (pid_ <= 0 || status_) return false;
  int raw = 0;
  const pid_t r = ::waitpid(pid_, &raw, WNOHANG);
  if (r == pid_) {
    status_ = decode_status(raw);
    return false;
  }
  return r == 0;
}

void Process::signal(int sig) {
  if (running()) ::kill(pid_, sig);
}

std::optional<int> Process::wait(std::chrono::milliseconds timeout) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (running()) {
    if (std::chrono::steady_clock::now() >= until) return std::nullopt;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return status_;
}

int Process::stop(std::chrono::milliseconds grace) {
  signal(SIGTERM);
  if (auto status = wait(grace)) return *status;
  signal(SIGKILL);
  return wait(std::chrono::milliseconds(5000)).value_or(-1);
}

std::string sibling_executable(const std::string& name) {
  const auto self = std::filesystem::read_symlink("/proc/self/exe");
  return (self.parent_path() / name).string();
}

}  // namespace fsnav
