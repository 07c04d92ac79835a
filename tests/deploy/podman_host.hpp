#pragma once
// Rootful podman for the deploy tests (../shared/notes/containers.md): the images through
// deploy/podman-host, podman's Docker-compatible API socket for docker-compose, commands run
// with that environment, and what a run may leave behind (containers, pods, networks,
// volumes, processes).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "fsnav/common/process.hpp"
#include "support/find_program.hpp"
#include "support/shipped_config.hpp"

namespace fsnav_deploy {

namespace fs = std::filesystem;
using fsnav::testing::find_program;
using namespace std::chrono_literals;

struct CommandResult {
  int status = -1;  // -1: timed out (the command was stopped)
  std::string output;  // stdout and stderr merged
  bool ok() const { return status == 0; }
};

class PodmanHost {
 public:
  // `state`: image storage and the cached base rootfs (kept between runs); `work`: this run's
  // scratch folder (the API socket, command output).
  PodmanHost(fs::path state, fs::path work)
      : state_(std::move(state)), work_(std::move(work)), socket_(work_ / "podman.sock") {
    fs::create_directories(state_);
    fs::create_directories(work_);
    env_ = {{"CONTAINERS_CONF", (fs::path(FSNAV_SOURCE_DIR) / "deploy/podman/containers.conf").string()},
            {"CONTAINERS_STORAGE_CONF", (state_ / "storage.conf").string()},
            {"DOCKER_HOST", "unix://" + socket_.string()}};
  }
  ~PodmanHost() { stop_service(); }

  // Why podman cannot run containers here, or "" when it can (deploy/podman-host check).
  std::string unavailable_reason() {
    if (find_program("docker-compose").empty()) return "docker-compose is not installed (scripts/setup installs it)";
    const CommandResult check = run(host_script(), {"check", state_.string()}, 60s);
    return check.ok() ? "" : "podman cannot run here: " + check.output;
  }

  // fsnav:<tag> from the binaries the suite has just built (the base image from debootstrap
  // the first time, then from the cached tarball).
  CommandResult build_runtime_image(const std::string& tag) {
    return run(host_script(), {"runtime-image", state_.string(), FSNAV_BIN_DIR, tag}, 900s);
  }

  // fsnav:<tag> from deploy/Dockerfile: scripts/setup and scripts/build inside the image (the
  // base image first, as for build_runtime_image).
  CommandResult build_image_from_source(const std::string& tag) {
    const CommandResult base = run(host_script(), {"base-image", state_.string()}, 900s);
    if (!base.ok()) return base;
    return podman({"build", "--pull=never", "--network", "host", "-f",
                   (fs::path(FSNAV_SOURCE_DIR) / "deploy/Dockerfile").string(), "-t", "fsnav:" + tag,
                   FSNAV_SOURCE_DIR},
                  std::chrono::hours(2));
  }

  // podman's API service on this run's socket; true once it answers.
  bool start_service() {
    service_ = std::make_unique<fsnav::Process>(fsnav::ProcessSpec{
        find_program("podman"), {"system", "service", "--time=0", "unix://" + socket_.string()}, env_,
        (work_ / "podman-service.log").string(), (work_ / "podman-service.log").string()});
    const auto until = std::chrono::steady_clock::now() + 30s;
    while (std::chrono::steady_clock::now() < until && service_->running()) {
      if (fs::exists(socket_) && podman({"--remote", "--url", "unix://" + socket_.string(), "version"}).ok()) return true;
      std::this_thread::sleep_for(100ms);
    }
    return false;
  }

  void stop_service() {
    if (service_) service_->stop(5000ms);
    service_.reset();
  }

  CommandResult podman(const std::vector<std::string>& args, std::chrono::milliseconds timeout = 60s) {
    return run(find_program("podman"), args, timeout);
  }

  // Runs a program with podman's environment and `extra_env`; stdout and stderr merged into
  // the result.
  CommandResult run(const std::string& program, const std::vector<std::string>& args,
                    std::chrono::milliseconds timeout, const std::map<std::string, std::string>& extra_env = {}) {
    const fs::path out = work_ / ("command-" + std::to_string(++commands_) + ".out");
    auto env = env_;
    env.insert(extra_env.begin(), extra_env.end());
    fsnav::Process process({program, args, env, out.string(), out.string()});
    const auto status = process.wait(timeout);
    CommandResult result;
    if (!status) process.stop(2000ms);
    result.status = status.value_or(-1);
    result.output = fsnav::testing::read_text(out);
    return result;
  }

  // Processes still running that belong to this podman: the API service on our socket, or a
  // conmon / container process under our storage (their command lines name its folders).
  std::vector<std::string> leftover_processes() const {
    std::vector<std::string> found;
    for (const auto& entry : fs::directory_iterator("/proc")) {
      const std::string pid = entry.path().filename().string();
      if (pid.find_first_not_of("0123456789") != std::string::npos || pid == std::to_string(::getpid())) continue;
      std::string cmdline = fsnav::testing::read_text(entry.path() / "cmdline");
      for (char& c : cmdline) c = c == '\0' ? ' ' : c;
      if (cmdline.find(socket_.string()) != std::string::npos || cmdline.find(state_.string()) != std::string::npos)
        found.push_back(pid + ": " + cmdline);
    }
    return found;
  }

  const std::map<std::string, std::string>& env() const { return env_; }

 private:
  static std::string host_script() { return (fs::path(FSNAV_SOURCE_DIR) / "deploy/podman-host").string(); }

  fs::path state_, work_, socket_;
  std::map<std::string, std::string> env_;
  std::unique_ptr<fsnav::Process> service_;
  int commands_ = 0;
};

}  // namespace fsnav_deploy
