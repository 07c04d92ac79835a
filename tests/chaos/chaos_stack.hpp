#pragma once
// A whole fsnav stack for chaos tests: a small generated building with sampled episodes,
// the six services under the launcher (restart on) with a copy of config/ tuned for
// speed and with model calls that really take their modelled time (so a deliberation
// lasts long enough to be interrupted), a results file written through fsnav-eval's
// run loop, and a listener on the deliberation trigger topic.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>
#include <thread>

#include "fsnav/common/config.hpp"
#include "fsnav/common/dds/reader.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/eval/arms.hpp"
#include "fsnav/eval/results_file.hpp"
#include "fsnav/eval/runner.hpp"
#include "fsnav/eval/stack_client.hpp"
#include "fsnav/launch/launcher.hpp"
#include "support/shipped_config.hpp"
#include "support/small_building.hpp"

namespace fsnav_chaos {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

using fsnav::testing::edit_config;
using fsnav::testing::read_text;

inline void write_text(const fs::path& path, const std::string& text) { std::ofstream(path) << text; }

inline bool pid_alive(pid_t pid) { return pid > 0 && ::kill(pid, 0) == 0; }

class ChaosStack : public ::testing::Test {
 protected:
  // Each test passes its own domain; `tune` may edit the config copy before launch;
  // `services` limits what is started (empty: all six).
  void start(int domain, const std::function<void(const fs::path& config)>& tune = {},
             std::vector<std::string> services = {}) {
    domain_ = domain;
    dir_ = fs::temp_directory_path() / ("fsnav_chaos_" + std::to_string(::getpid()) + "_" + std::to_string(domain));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "buildings");
    const fs::path config = dir_ / "config";
    ASSERT_NO_FATAL_FAILURE(fsnav::testing::copy_shipped_config(config));
    // A proxy port of its own: chaos tests run in parallel with each other and with other stacks.
    ASSERT_NO_FATAL_FAILURE(fsnav::testing::tune_for_a_test_stack(config, dir_));
    fsnav::testing::model_calls_take_their_time(config, "1.0");
    if (tune) tune(config);
    ASSERT_NO_FATAL_FAILURE(make_episodes());

    // Our participant exists before the services start, as fsnav-eval's does: each new
    // service then announces itself to it, instead of it having to catch their periodic
    // announcements.
    participant_ = std::make_unique<fsnav::dds::Participant>(domain, "chaos_test");
    triggers_ = std::make_unique<fsnav::dds::Reader<fsnav_msg_Trigger>>(*participant_, fsnav::topics::kTrigger);

    fsnav::launch::LaunchOptions options;
    options.domain = domain;
    options.config_dir = config.string();
    options.log_dir = (dir_ / "logs").string();
    options.bin_dir = FSNAV_BIN_DIR;
    options.max_backoff = 1000ms;  // restarts come quickly in tests
    options.services = std::move(services);
    launcher_ = std::make_unique<fsnav::launch::Launcher>(options);
    launcher_->start_all();

    fsnav::eval::StackClientOptions client_options;
    client_options.episode_timeout = 240000ms;
    client_options.idle = [this] { launcher_->supervise(); };
    client_ = std::make_unique<fsnav::eval::StackClient>(*participant_, client_options);
    ASSERT_TRUE(client_->wait_for_stack(30000ms)) << "the stack did not come up; logs in " << dir_.string();
    arms_ = fsnav::eval::load_arms(fsnav::Config::load((config / "arms.yaml").string()));
  }

  void TearDown() override {
    if (launcher_) {
      std::vector<pid_t> pids;
      for (const auto& s : {"sim_bridge", "reactive_base", "memory_store", "verification_gate", "deliberator",
                            "vlm_proxy"})
        pids.push_back(launcher_->pid_of(s));
      client_.reset();
      triggers_.reset();
      participant_.reset();
      launcher_->stop_all();
      launcher_.reset();
      for (pid_t pid : pids) EXPECT_FALSE(pid_alive(pid)) << "orphan process " << pid;
    }
    if (!HasFailure()) fs::remove_all(dir_);
  }

  // Episodes on one small one-floor building, the farthest first (they need deliberation).
  void make_episodes() {
    const fsnav::testing::SmallBuilding small = fsnav::testing::make_small_building(dir_ / "buildings");
    building_path_ = small.building_path;
    episodes_ = std::move(small.episodes);
  }

  const fsnav::eval::Arm& arm(const std::string& name) const {
    const fsnav::eval::Arm* found = fsnav::eval::find_arm(arms_, name);
    if (!found) throw std::invalid_argument("no arm " + name);
    return *found;
  }

  // Runs one episode under `arm_name`; `during` runs on a helper thread while it executes.
  fsnav::eval::EpisodeOutcome run(size_t episode, const std::string& arm_name, int max_steps,
                                  const std::function<void()>& during = {}) {
    fsnav::eval::EpisodeRequest request;
    request.arm = &arm(arm_name);
    request.episode = &episodes_.at(episode);
    request.run_id = "chaos" + std::to_string(domain_);
    request.stack_episode_id = arm_name + "/" + episodes_.at(episode).episode_id + "/" + std::to_string(++runs_);
    request.max_steps = max_steps;
    request.seed = 5;
    std::thread side;
    if (during) side = std::thread(during);
    auto outcome = client_->execute(request);
    if (side.joinable()) side.join();
    return outcome;
  }

  // Blocks until the base publishes a deliberation trigger (or the timeout passes).
  bool wait_for_trigger(std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      if (triggers_->wait(50ms) && !triggers_->take_all().empty()) return true;
    }
    return false;
  }

  pid_t pid_of(const std::string& service) const { return launcher_->pid_of(service); }

  int domain_ = 0;
  fs::path dir_;
  std::string building_path_;
  std::vector<fsnav::eval::EpisodeEntry> episodes_;
  fsnav::eval::ArmCatalog arms_;
  std::unique_ptr<fsnav::launch::Launcher> launcher_;
  std::unique_ptr<fsnav::dds::Participant> participant_;
  std::unique_ptr<fsnav::dds::Reader<fsnav_msg_Trigger>> triggers_;
  std::unique_ptr<fsnav::eval::StackClient> client_;
  int runs_ = 0;
};

}  // namespace fsnav_chaos
