// One stack per DDS domain, end to end (own domains 130-135): four fsnav-eval runs started at
// the same instant each start their own (fake) stack on a domain of their own and record
// exactly their own episodes; fsnav-launch refuses a domain where a stack runs, naming its
// services, and a domain another launcher holds, naming the holder.
#include <gtest/gtest.h>
#include <signal.h>

#include <filesystem>
#include <regex>
#include <set>

#include "support/shipped_config.hpp"
#include "fsnav/common/domain_claim.hpp"
#include "fsnav/common/process.hpp"
#include "fsnav/common/service.hpp"
#include "fsnav/common/wait.hpp"
#include "fsnav/eval/results_file.hpp"
#include "temp_dir.hpp"

namespace fsnav::eval {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using testing::read_text;
using testing::TempDir;
using testing::write_text;

const std::string kBin = FSNAV_BIN_DIR;

// A bin folder whose six services are the fake stack under their names: its sim_bridge answers
// episode specs, the other five are present on the domain and do nothing.
fs::path fake_bin_dir(const TempDir& dir) {
  const fs::path bin = dir.path() / "fake-bin";
  fs::create_directories(bin);
  for (const auto& service : kServiceNames) fs::create_symlink(kBin + "/fsnav_test_eval_fake_stack", bin / service);
  return bin;
}

// The shipped config with fsnav-eval's domains at [first, last] and its locks in the temp dir.
fs::path eval_config(const TempDir& dir, int first, int last) {
  const fs::path config = dir.path() / "config";
  fsnav::testing::copy_shipped_config(config);
  fsnav::testing::edit_config(config / "eval.yaml", "first: *[0-9]+", "first: " + std::to_string(first));
  fsnav::testing::edit_config(config / "eval.yaml", "last: *[0-9]+", "last: " + std::to_string(last));
  fsnav::testing::edit_config(config / "eval.yaml", "lock_dir: *[^ #\n]+", "lock_dir: " + dir.file("locks"));
  return config;
}

std::string episodes_of_run(const TempDir& dir, int run) {
  std::string text;
  for (int i = 0; i < 3; ++i)
    text += R"({"episode_id":"Run)" + std::to_string(run) + ":" + std::to_string(i) +
            R"(","building":"Alpha","goal_category":"tv_monitor","floor":0,"start_m":[0.5,1.5],"start_yaw_rad":1.0})" + "\n";
  const std::string path = dir.file("episodes-" + std::to_string(run) + ".jsonl");
  write_text(path, text);
  return path;
}

std::optional<int> logged_domain(const std::string& log) {
  std::smatch m;
  if (!std::regex_search(log, m, std::regex("stack ready on domain ([0-9]+)"))) return std::nullopt;
  return std::stoi(m[1]);
}

TEST(EvalDomainClaims, FourRunsStartedAtOnceGetFourDomainsAndOnlyTheirOwnEpisodes) {
  TempDir dir;
  const fs::path bin = fake_bin_dir(dir), config = eval_config(dir, 130, 135);
  write_text(dir.file("buildings/Alpha.json"), "{}");
  std::vector<std::unique_ptr<Process>> runs;
  for (int run = 0; run < 4; ++run) {
    ProcessSpec spec;
    spec.program = kBin + "/fsnav-eval";
    spec.args = {"run", "--buildings", dir.file("buildings"), "--episodes", episodes_of_run(dir, run), "--arms", "full",
                 "--out", dir.file("out" + std::to_string(run)), "--seed", "5", "--stack-bin-dir", bin.string(),
                 "--config-dir", config.string()};
    spec.stdout_file = spec.stderr_file = dir.file("run" + std::to_string(run) + ".log");
    runs.push_back(std::make_unique<Process>(spec));
  }
  std::set<int> domains;
  for (int run = 0; run < 4; ++run) {
    const auto status = runs[run]->wait(120s);
    const std::string log = read_text(dir.file("run" + std::to_string(run) + ".log"));
    ASSERT_EQ(status.value_or(-1), 0) << log;
    const auto domain = logged_domain(log);
    ASSERT_TRUE(domain) << log;
    domains.insert(*domain);
    std::set<std::string> ids;
    for (const auto& r : load_results(dir.file("out" + std::to_string(run) + "/episodes.jsonl")).records) {
      EXPECT_TRUE(r.ok()) << r.error;
      ids.insert(r.episode_id);
    }
    const std::string prefix = "Run" + std::to_string(run) + ":";
    EXPECT_EQ(ids, (std::set<std::string>{prefix + "0", prefix + "1", prefix + "2"})) << log;
  }
  EXPECT_EQ(domains.size(), 4u);
}

class LaunchDomainClaims : public ::testing::Test {
 protected:
  Process launch(int domain, const std::string& name) {
    ProcessSpec spec;
    spec.program = kBin + "/fsnav-launch";
    spec.args = {"--domain", std::to_string(domain), "--config-dir", config_.string(), "--log-dir", dir_.file(name + "-logs"),
                 "--bin-dir", bin_.string(), "--lock-dir", dir_.file("locks")};
    spec.stdout_file = spec.stderr_file = dir_.file(name + ".out");
    return Process(spec);
  }
  std::string output(const std::string& name) const { return read_text(dir_.file(name + ".out")); }

  TempDir dir_;
  fs::path bin_ = fake_bin_dir(dir_);
  fs::path config_ = eval_config(dir_, 130, 135);
};

TEST_F(LaunchDomainClaims, ADomainWithARunningStackIsRefusedNamingItsServices) {
  ProcessSpec stack;
  stack.program = (bin_ / "sim_bridge").string();
  stack.args = {"--domain", "134"};
  stack.env["CYCLONEDDS_URI"] = "file://" + (config_ / "cyclonedds.xml").string();
  Process running(stack);
  ASSERT_TRUE(wait_until([] { return !fsnav_participants_on(134, 200ms).empty(); }, 30s, 20ms));
  Process second = launch(134, "second");
  const auto status = second.wait(30s);
  ASSERT_TRUE(status.has_value()) << "the launcher started a second stack on domain 134";
  EXPECT_EQ(*status, 1);
  EXPECT_NE(output("second").find("DDS domain 134 already has fsnav participants: sim_bridge"), std::string::npos)
      << output("second");
  EXPECT_EQ(output("second").find("started "), std::string::npos) << "a service was started: " << output("second");
}

TEST_F(LaunchDomainClaims, ADomainAnotherLauncherHoldsIsRefusedNamingTheHolder) {
  Process first = launch(135, "first");
  ASSERT_TRUE(wait_until([&] { return output("first").find("started vlm_proxy") != std::string::npos; }, 30s, 20ms))
      << output("first");
  Process second = launch(135, "second");
  const auto status = second.wait(30s);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 1);
  EXPECT_NE(output("second").find("DDS domain 135 is held by another fsnav stack (pid " + std::to_string(first.pid())),
            std::string::npos)
      << output("second");
  first.signal(SIGTERM);
  EXPECT_EQ(first.wait(15s).value_or(-1), 0) << output("first");
}

}  // namespace
}  // namespace fsnav::eval
