// Each of the six service executables, run with a flag it does not know, a missing value, a
// stray argument and --help / -h. A refused command line must end the process before it
// joins DDS, so these runs take no domain and need no configuration.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "../support/temp_dir.hpp"
#include "fsnav/common/process.hpp"
#include "fsnav/common/service.hpp"

namespace {

struct Outcome {
  int status = -1;
  std::string out;
  std::string err;
};

std::string text_of(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Runs `service` with `args`; a process that is still running after 20 s failed the test
// (it did not stop at its command line).
Outcome run(const std::string& service, const std::vector<std::string>& args) {
  const fsnav::testing::TempDir dir("cli-" + service);
  fsnav::ProcessSpec spec;
  spec.program = std::string(FSNAV_BIN_DIR) + "/" + service;
  spec.args = args;
  spec.stdout_file = dir.file("out");
  spec.stderr_file = dir.file("err");
  fsnav::Process process(spec);
  const auto status = process.wait(std::chrono::seconds(20));
  Outcome result;
  result.status = status ? *status : process.stop();
  if (!status) ADD_FAILURE() << service << " still running after 20 s";
  result.out = text_of(dir.file("out"));
  result.err = text_of(dir.file("err"));
  return result;
}

class ServiceCommandLine : public ::testing::TestWithParam<std::string> {};

TEST_P(ServiceCommandLine, AnUnknownFlagIsRefusedByName) {
  const Outcome r = run(GetParam(), {"--domain", "3", "--bogus-flag"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--bogus-flag"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("allowed flags: --domain N"), std::string::npos) << r.err;
}

TEST_P(ServiceCommandLine, AMissingValueIsRefusedByName) {
  const Outcome r = run(GetParam(), {"--config-dir"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--config-dir needs a value"), std::string::npos) << r.err;
}

TEST_P(ServiceCommandLine, AStrayArgumentIsRefusedByName) {
  const Outcome r = run(GetParam(), {"stray-argument"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("'stray-argument'"), std::string::npos) << r.err;
}

TEST_P(ServiceCommandLine, HelpPrintsTheUsage) {
  for (const std::string flag : {"--help", "-h"}) {
    const Outcome r = run(GetParam(), {flag});
    EXPECT_EQ(r.status, 0) << flag << ": " << r.err;
    EXPECT_EQ(r.out.rfind("usage: " + GetParam(), 0), 0u) << flag << ": " << r.out;
    EXPECT_NE(r.out.find("--domain N"), std::string::npos) << r.out;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryService, ServiceCommandLine, ::testing::ValuesIn(fsnav::kServiceNames),
                         [](const auto& info) { return info.param; });

// The flags each service's callers pass today (fsnav-launch, fsnav-eval, the compose file,
// the tests) stay known: --help after them still prints the usage.
TEST(ServiceCommandLine, TheFlagsPassedTodayAreKnown) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> lines{
      {"reactive_base", {"--episode-log-dir", "/tmp/episodes"}},
      {"vlm_proxy", {"--listen", "127.0.0.1:0", "--port-file", "/tmp/port", "--backend", "sim"}},
      {"sim_bridge", {"--make-set", "hm3d-like", "--cache", "/tmp/sets", "--config", "config/sets.yaml"}},
  };
  for (const auto& [service, args] : lines) {
    std::vector<std::string> full{"--domain", "3", "--config-dir", "config", "--log-dir", "/tmp/logs",
                                  "--log-level", "warn", "--vlm-address", "127.0.0.1:50051"};
    full.insert(full.end(), args.begin(), args.end());
    full.push_back("--help");
    const Outcome r = run(service, full);
    EXPECT_EQ(r.status, 0) << service << ": " << r.err;
  }
}

TEST(ServiceCommandLine, ABackendOfNoOneIsRefusedWithTheBackendsAllowed) {
  const Outcome r = run("vlm_proxy", {"--backend", "nope"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("sim, openai, replay"), std::string::npos) << r.err;
}

TEST(ServiceCommandLine, ASimToolFlagWithoutItsModeIsRefused) {
  const Outcome r = run("sim_bridge", {"--count", "3"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--count is a flag of --sample-episodes only"), std::string::npos) << r.err;
}

}  // namespace
