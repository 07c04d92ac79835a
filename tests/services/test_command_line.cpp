// Each of the six service executables and the five tools, run with a flag it does not know, a
// missing value, a stray argument and --help / -h (the tools also with a bad number, an unknown
// command and each command's --help). A refused command line must end the process before it
// joins DDS, so these runs take no domain and need no configuration.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

#include "support/temp_dir.hpp"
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

// spdlog would read "warning" as warn; the flag takes only the levels its help lists.
TEST(ServiceCommandLine, ALogLevelNotAllowedIsRefusedWithTheLevelsAllowed) {
  for (const auto& service : fsnav::kServiceNames) {
    const Outcome r = run(service, {"--domain", "3", "--log-level", "warning"});
    EXPECT_EQ(r.status, 2) << service << ": " << r.err;
    EXPECT_NE(r.err.find("--log-level 'warning': allowed values are trace, debug, info, warn, error, off"),
              std::string::npos)
        << service << ": " << r.err;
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

// ---------------------------------------------------------------- the tools

// A tool and a wrong line of each kind; the lines are right but for the one mistake.
struct ToolLines {
  std::string tool;
  std::vector<std::string> commands;  // each command word (none: the tool has none)
  std::vector<std::string> unknown_flag;
  std::vector<std::string> missing_value;
  std::string missing_value_flag;
  std::vector<std::string> bad_number;
  std::string bad_number_text;  // how the error names it: "--limit 'many'"
  std::vector<std::string> stray_argument;
};

const std::vector<ToolLines> kTools{
    {"fsnav-ctl", {"stats", "set-backend", "reload"}, {"--bogus-flag", "stats"}, {"stats", "--timeout"}, "--timeout",
     {"--timeout", "soon", "stats"}, "--timeout 'soon'", {"stats", "stray-argument"}},
    {"fsnav-spy", {"list", "echo", "hz", "record", "replay", "info", "bridge"},
     {"--domain", "3", "list", "--bogus-flag"}, {"echo", "fsnav/sim/clock", "--count"}, "--count",
     {"--domain", "3", "hz", "fsnav/sim/clock", "--seconds", "soon"}, "--seconds 'soon'",
     {"echo", "fsnav/sim/clock", "stray-argument"}},
    {"fsnav-launch", {}, {"--domain", "3", "--bogus-flag"}, {"--config-dir"}, "--config-dir", {"--domain", "many"},
     "--domain 'many'", {"stray-argument"}},
    {"fsnav-map", {}, {"logs", "--out", "m.png", "--bogus-flag"}, {"logs", "--out"}, "--out",
     {"logs", "--out", "m.png", "--floor", "top"}, "--floor 'top'", {"logs", "stray-argument", "--out", "m.png"}},
    {"fsnav-eval", {"run", "merge", "stats", "report", "audit", "help"}, {"run", "--bogus-flag"},
     {"stats", "--results"}, "--results", {"run", "--limit", "many"}, "--limit 'many'",
     {"stats", "--results", "r.jsonl", "stray-argument"}},
};

void PrintTo(const ToolLines& lines, std::ostream* out) { *out << lines.tool; }

class ToolCommandLine : public ::testing::TestWithParam<ToolLines> {};

TEST_P(ToolCommandLine, HelpPrintsTheUsage) {
  const ToolLines& t = GetParam();
  for (const std::string flag : {"--help", "-h"}) {
    const Outcome r = run(t.tool, {flag});
    EXPECT_EQ(r.status, 0) << flag << ": " << r.err;
    EXPECT_EQ(r.out.rfind("usage: " + t.tool, 0), 0u) << flag << ": " << r.out;
    EXPECT_EQ(r.err, "") << flag;
  }
  // Each command's --help is the tool's usage, whatever the command would need.
  for (const auto& command : t.commands) {
    const Outcome r = run(t.tool, {command, "--help"});
    EXPECT_EQ(r.status, 0) << command << ": " << r.err;
    EXPECT_NE(r.out.find("\n  " + command), std::string::npos) << command << ": " << r.out;
  }
}

TEST_P(ToolCommandLine, AnUnknownFlagIsRefusedByName) {
  const Outcome r = run(GetParam().tool, GetParam().unknown_flag);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("unknown flag '--bogus-flag'; allowed flags"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--help prints the usage"), std::string::npos) << r.err;
}

TEST_P(ToolCommandLine, AMissingValueIsRefusedByName) {
  const Outcome r = run(GetParam().tool, GetParam().missing_value);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(GetParam().missing_value_flag + " needs a value"), std::string::npos) << r.err;
}

TEST_P(ToolCommandLine, ABadNumberIsRefusedByName) {
  const Outcome r = run(GetParam().tool, GetParam().bad_number);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(GetParam().bad_number_text + ": allowed values are "), std::string::npos) << r.err;
}

TEST_P(ToolCommandLine, AStrayArgumentIsRefusedByName) {
  const Outcome r = run(GetParam().tool, GetParam().stray_argument);
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("unexpected argument 'stray-argument'"), std::string::npos) << r.err;
}

INSTANTIATE_TEST_SUITE_P(EveryTool, ToolCommandLine, ::testing::ValuesIn(kTools),
                         [](const auto& info) { return info.param.tool.substr(std::string("fsnav-").size()); });

TEST(ToolCommandLine, AnUnknownCommandIsRefusedWithTheCommandsAllowed) {
  for (const ToolLines& t : kTools) {
    if (t.commands.empty()) continue;
    const Outcome r = run(t.tool, {"bogus-command"});
    EXPECT_EQ(r.status, 2) << t.tool << ": " << r.err;
    EXPECT_NE(r.err.find("unknown command 'bogus-command'; allowed commands: " + t.commands[0] + ", " + t.commands[1]),
              std::string::npos)
        << r.err;
  }
}

TEST(ToolCommandLine, FsnavEvalRefusesALogLevelNotAllowed) {
  const Outcome r = run("fsnav-eval", {"run", "--set", "hm3d-like", "--log-level", "critical"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--log-level 'critical': allowed values are trace, debug, info, warn, error, off"),
            std::string::npos)
      << r.err;
}

// A misspelt service in --only would start an incomplete stack that waits for a service forever.
TEST(ToolCommandLine, FsnavLaunchRefusesAnUnknownServiceInOnly) {
  const Outcome r = run("fsnav-launch", {"--domain", "3", "--only", "sim_bridge,memory-store"});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("--only: unknown service 'memory-store'; allowed services: sim_bridge, reactive_base, "
                       "memory_store, verification_gate, deliberator, vlm_proxy"),
            std::string::npos)
      << r.err;
}

// The lines the tools' callers pass today (scripts/run, config/eval.yaml's map_command, the
// tests, the docs) stay known: --help after them still prints the usage.
TEST(ToolCommandLine, TheLinesPassedTodayAreKnown) {
  const std::vector<std::pair<std::string, std::vector<std::string>>> lines{
      {"fsnav-eval", {"run", "--set", "hm3d-like", "--arms", "full,reactive_only", "--limit", "6", "--seed", "1", "--out",
                      "/tmp/o", "--config-dir", "config", "--out", "/tmp/p", "--shard", "0/4"}},
      {"fsnav-eval", {"--set", "hm3d-like", "--attach", "7", "--timeout-s", "30", "--stack-bin-dir", "bin",
                      "--log-level", "warn", "--benchmark", "b"}},
      {"fsnav-eval", {"run", "--buildings", "b", "--episodes", "e.jsonl"}},
      {"fsnav-eval", {"merge", "--out", "m.jsonl", "a.jsonl", "b.jsonl"}},
      {"fsnav-eval", {"stats", "--results", "r.jsonl", "--json", "--config-dir", "config"}},
      {"fsnav-eval", {"report", "--results", "r.jsonl", "--out", "d", "--config-dir", "config"}},
      {"fsnav-eval", {"audit", "--results", "r.jsonl", "--episode-logs", "d"}},
      {"fsnav-map", {"logs/episodes", "--episode", "full/E1", "--out", "m.png", "--floor", "-1", "--building", "b.json",
                     "--buildings", "d"}},
      {"fsnav-map", {"logs/episodes", "--episode", "full/E1", "--3d", "--out", "m.3d.png", "--bt-out", "m.bt"}},
      {"fsnav-map", {"logs/episodes/full_E1", "--3d", "--bt", "map3d.bt", "--out", "m.3d.png"}},
      {"fsnav-ctl", {"--config-dir", "config", "--address", "127.0.0.1:1", "--token-file", "t", "--timeout", "2",
                     "set-backend", "replay", "--config", "c.yaml"}},
      {"fsnav-spy", {"--domain", "3", "list", "--json", "--wait", "5"}},
      {"fsnav-spy", {"--domain", "3", "echo", "fsnav/trace/step", "--count", "2", "--seconds", "1"}},
      {"fsnav-spy", {"--domain", "3", "record", "--out", "r.mcap", "--topic", "a", "--topic", "b", "--duration", "1",
                     "--compression", "lz4"}},
      {"fsnav-spy", {"--domain", "3", "replay", "r.mcap", "--rate", "0", "--wait", "15", "--topic", "a"}},
      {"fsnav-spy", {"--domain", "3", "bridge", "--port", "8765", "--address", "0.0.0.0", "--queue-mb", "0.5"}},
      {"fsnav-launch", {"--domain", "41", "--config-dir", "c", "--log-dir", "l", "--bin-dir", "b", "--lock-dir", "k",
                        "--only", "sim_bridge,vlm_proxy", "--no-restart"}},
  };
  for (const auto& [tool, args] : lines) {
    std::vector<std::string> full = args;
    full.push_back("--help");
    const Outcome r = run(tool, full);
    EXPECT_EQ(r.status, 0) << tool << ": " << r.err;
  }
  // What follows fsnav-launch's -- is the services', unread: --help there is a service's.
  const Outcome passed_on = run("fsnav-launch", {"--domain", "3", "--bogus-flag", "--", "--help"});
  EXPECT_EQ(passed_on.status, 2) << passed_on.err;
}

}  // namespace
