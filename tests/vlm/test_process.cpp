// vlm_proxy and fsnav-ctl as real processes on loopback (DDS domain 61): start, answer,
// stats / set-backend / reload through the CLI, SIGHUP reload, clean stop.
#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "support/temp_dir.hpp"
#include "fsnav/common/process.hpp"
#include "fsnav/common/wait.hpp"
#include "fsnav/vlm_client/client.hpp"

using namespace fsnav::vlm;
using fsnav::vlm_client::VlmClient;

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct ProxyProcess : ::testing::Test {
  void SetUp() override {
    std::ofstream(dir + "/calls.jsonl")
        << R"({"run_id":"r","decision_id":"d","task":"verify","text":"{\"is_target\":true,\"confidence\":0.9}"})" << "\n";
    std::ofstream(dir + "/vlm_proxy.yaml") << R"(listen: 127.0.0.1:0
admin_token_file: admin.token
backend: replay
budgets: {deliberation_calls: 20, deliberation_image_calls: 10, gate_calls: 5, floor_calls: 2, decision_limit_s: 180}
breaker: {failure_threshold: 3, cooldown_s: 30}
latency_buckets_s: [1, 2, 4]
backends:
  replay: {log: calls.jsonl}
)";
    proxy.emplace(fsnav::ProcessSpec{fsnav::sibling_executable("vlm_proxy"),
                                     {"--domain", "61", "--config-dir", dir, "--port-file", dir + "/port"},
                                     {},
                                     dir + "/proxy.log",
                                     dir + "/proxy.log"});
    // Generous: a loaded machine may take seconds to start the process.
    fsnav::wait_until([&] { return !slurp(dir + "/port").empty(); }, std::chrono::milliseconds(15000),
                      std::chrono::milliseconds(10));
    ASSERT_FALSE(slurp(dir + "/port").empty()) << slurp(dir + "/proxy.log");
    address = "127.0.0.1:" + std::to_string(std::stoi(slurp(dir + "/port")));
  }

  void TearDown() override {
    if (proxy) {
      EXPECT_EQ(proxy->stop(), 0) << slurp(dir + "/proxy.log");
    }
  }

  // Runs fsnav-ctl with `args`; its exit status, stdout in `out`.
  int ctl(const std::vector<std::string>& args, std::string& out) {
    std::vector<std::string> full{"--config-dir", dir, "--address", address};
    full.insert(full.end(), args.begin(), args.end());
    std::filesystem::remove(dir + "/ctl.out");  // Process appends to its output files
    fsnav::Process p({fsnav::sibling_executable("fsnav-ctl"), full, {}, dir + "/ctl.out", dir + "/ctl.err"});
    const auto status = p.wait(std::chrono::seconds(20));
    out = slurp(dir + "/ctl.out");
    return status.value_or(-1);
  }

  fsnav::testing::TempDir tmp{"vlm-process"};  // first: removed after the proxy has stopped
  std::string dir = tmp.str();
  std::string address;
  std::optional<fsnav::Process> proxy;
};

CompleteRequest verify() {
  CompleteRequest r;
  r.set_run_id("r");
  r.set_decision_id("d");
  r.set_purpose(PURPOSE_GATE);
  r.set_task(TASK_VERIFY);
  r.add_parts()->set_text("Is this a bed?");
  return r;
}

}  // namespace

TEST_F(ProxyProcess, ServesAndIsOperatedThroughTheCli) {
  VlmClient client(address);
  const auto reply = client.complete(verify(), std::chrono::steady_clock::now() + std::chrono::seconds(5));
  EXPECT_EQ(reply.refusal(), REFUSAL_NONE) << reply.message();
  EXPECT_TRUE(reply.parsed());
  EXPECT_EQ(reply.backend(), "replay");

  std::string out;
  ASSERT_EQ(ctl({"stats"}, out), 0) << slurp(dir + "/ctl.err");
  const auto stats = nlohmann::json::parse(out);
  EXPECT_EQ(stats["backend"], "replay");
  EXPECT_EQ(stats["calls"], "1");  // proto3 JSON writes uint64 as a string

  EXPECT_EQ(ctl({"set-backend", "replay", "--config", dir + "/missing.yaml"}, out), 1);
  EXPECT_EQ(nlohmann::json::parse(out)["ok"], false);
  ASSERT_EQ(ctl({"set-backend", "replay"}, out), 0) << out;
  ASSERT_EQ(ctl({"reload"}, out), 0) << out;
  EXPECT_EQ(ctl({"stats", "extra"}, out), 2) << "usage error";
  EXPECT_EQ(ctl({"--token-file", dir + "/calls.jsonl", "stats"}, out), 1) << "wrong token";

  proxy->signal(SIGHUP);
  const bool reloaded = fsnav::wait_until(
      [&] { return slurp(dir + "/proxy.log").find("SIGHUP reload: ok") != std::string::npos; },
      std::chrono::milliseconds(15000), std::chrono::milliseconds(10));
  EXPECT_TRUE(reloaded) << slurp(dir + "/proxy.log");
  ASSERT_EQ(ctl({"stats"}, out), 0);
  EXPECT_EQ(nlohmann::json::parse(out)["swaps"], "3");
}

TEST_F(ProxyProcess, TokenFileIsCreatedOnFirstStart) {
  const std::string token = slurp(dir + "/admin.token");
  EXPECT_EQ(token.size(), 33u);  // 32 hex digits and a newline
  EXPECT_EQ(slurp(dir + "/proxy.log").find(token.substr(0, 32)), std::string::npos) << "the token is never logged";
}

TEST(ProxyProcessConfig, WrongConfigStopsTheProcessNamingTheKey) {
  const fsnav::testing::TempDir tmp("vlm-badcfg");
  const std::filesystem::path dir = tmp.path();
  std::ofstream(dir / "vlm_proxy.yaml") << "listen: 127.0.0.1:0\nadmin_token_file: t\nbackend: gpt5\n";
  fsnav::Process p({fsnav::sibling_executable("vlm_proxy"),
                    {"--domain", "62", "--config-dir", dir.string()},
                    {},
                    (dir / "log").string(),
                    (dir / "log").string()});
  EXPECT_EQ(p.wait(std::chrono::seconds(20)).value_or(-1), 1);
  const std::string log = slurp((dir / "log").string());
  EXPECT_NE(log.find("backend"), std::string::npos) << log;
  EXPECT_NE(log.find("gpt5"), std::string::npos) << log;
}
