// The launcher starts all six services, each sees the other five, a crashed one is
// restarted, and SIGINT stops them all with status 0 and no orphan.
#include <gtest/gtest.h>

#include <signal.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "support/shipped_config.hpp"
#include "support/temp_dir.hpp"
#include "fsnav/common/loopback_port.hpp"
#include "fsnav/common/process.hpp"
#include "fsnav/common/service.hpp"
#include "fsnav/common/wait.hpp"

namespace {

using namespace std::chrono_literals;

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

template <class F>
bool eventually(F condition, std::chrono::milliseconds timeout) {
  return fsnav::wait_until(condition, timeout, 20ms);
}

bool pid_alive(pid_t pid) { return ::kill(pid, 0) == 0; }

class LauncherTest : public ::testing::Test {
 protected:
  fsnav::Process launch(int domain) {
    fsnav::testing::copy_shipped_config(config_dir_);
    fsnav::ProcessSpec spec;
    spec.program = std::string(FSNAV_BIN_DIR) + "/fsnav-launch";
    // The stack's own proxy port (`-- ARGS` go to every service): the default one may be taken
    // by a stack running beside the tests, or by the other launcher test under ctest -j.
    spec.args = {"--domain", std::to_string(domain), "--config-dir", config_dir_.string(),
                 "--log-dir", log_dir_.string(), "--",
                 "--vlm-address", "127.0.0.1:" + std::to_string(fsnav::free_loopback_port())};
    spec.stdout_file = spec.stderr_file = out_file_;
    return fsnav::Process(spec);
  }

  bool all_see_each_other() {
    for (const auto& service : fsnav::kServiceNames) {
      if (read_text(log_dir_ / (service + ".log")).find("sees all 5 other services") == std::string::npos) return false;
    }
    return true;
  }

  fsnav::testing::TempDir tmp_{"launch-test"};
  std::filesystem::path config_dir_ = tmp_.path() / "config";  // the proxy writes its admin token there
  std::filesystem::path log_dir_ = tmp_.path() / "logs";        // the launcher creates it
  std::string out_file_ = tmp_.file("launch.out");
};

TEST_F(LauncherTest, StartsSixServicesThatSeeEachOtherAndStopsCleanly) {
  fsnav::Process launcher = launch(31);
  ASSERT_TRUE(eventually([&] { return all_see_each_other(); }, 20000ms)) << read_text(out_file_);

  launcher.signal(SIGINT);
  const auto status = launcher.wait(15000ms);
  ASSERT_TRUE(status.has_value()) << "launcher did not stop";
  EXPECT_EQ(*status, 0) << read_text(out_file_);
  const std::string out = read_text(out_file_);
  for (const auto& service : fsnav::kServiceNames) {
    EXPECT_NE(out.find(service + " stopped (status 0)"), std::string::npos) << service;
    EXPECT_NE(read_text(log_dir_ / (service + ".log")).find(service + " stopping on signal"), std::string::npos);
  }
}

TEST_F(LauncherTest, RestartsACrashedServiceAndLeavesNoOrphan) {
  fsnav::Process launcher = launch(32);
  ASSERT_TRUE(eventually([&] { return all_see_each_other(); }, 20000ms));
  // The launcher logs each child's pid; kill the deliberator with SIGKILL.
  const std::string out = read_text(out_file_);
  const auto at = out.find("started deliberator (pid ");
  ASSERT_NE(at, std::string::npos);
  const pid_t first = std::stoi(out.substr(at + std::string("started deliberator (pid ").size()));
  ASSERT_EQ(::kill(first, SIGKILL), 0);
  ASSERT_TRUE(eventually([&] {
    const std::string now = read_text(out_file_);
    return now.find("started deliberator (pid ", at + 1) != std::string::npos;
  }, 10000ms)) << "deliberator was not restarted";

  launcher.signal(SIGTERM);
  ASSERT_TRUE(launcher.wait(15000ms).has_value());
  const std::string final_out = read_text(out_file_);
  const auto second_at = final_out.find("started deliberator (pid ", at + 1);
  const pid_t second = std::stoi(final_out.substr(second_at + std::string("started deliberator (pid ").size()));
  EXPECT_FALSE(pid_alive(second));
}

// Arguments after `--` that the services refuse (exit status 2) are not retried: the same
// command line fails the same way. The launcher stops the others and exits with status 2.
TEST_F(LauncherTest, AServiceThatRefusesItsCommandLineIsNotRestarted) {
  fsnav::ProcessSpec spec;
  spec.program = std::string(FSNAV_BIN_DIR) + "/fsnav-launch";
  fsnav::testing::copy_shipped_config(config_dir_);
  spec.args = {"--domain", "41", "--config-dir", config_dir_.string(), "--log-dir", log_dir_.string(), "--",
               "--bogus-flag"};
  spec.stdout_file = spec.stderr_file = out_file_;
  fsnav::Process launcher(spec);
  const auto status = launcher.wait(20000ms);
  ASSERT_TRUE(status.has_value()) << "the launcher kept running: " << read_text(out_file_);
  EXPECT_EQ(*status, fsnav::kUsageExitStatus) << read_text(out_file_);
  const std::string out = read_text(out_file_);
  EXPECT_NE(out.find("refused its command line"), std::string::npos) << out;
  EXPECT_EQ(out.find("restarting in"), std::string::npos) << out;
}

}  // namespace
