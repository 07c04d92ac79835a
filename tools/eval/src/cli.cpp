#include "fsnav/eval/cli.hpp"

#include <climits>
#include <iostream>
#include <stdexcept>
#include <string>

#include "fsnav/common/command_line.hpp"
#include "fsnav/common/log.hpp"
#include "fsnav/common/shutdown.hpp"
#include "fsnav/eval/arms.hpp"
#include "fsnav/eval/commands.hpp"

namespace fsnav::eval {
namespace {

const Flag kConfigDir{"--config-dir", "DIR", "the configuration folder (default config)"};
const Flag kResults{"--results", "FILE.jsonl", "a run's episodes.jsonl"};

const Tool kEval{
    .name = "fsnav-eval",
    .commands =
        {{.name = "run",
          .flags = {{"--set", "NAME", "a built-in set (hm3d-like, mp3d-like, ...), generated on first use"},
                    {"--buildings", "DIR", "instead of --set: the buildings, with --episodes"},
                    {"--episodes", "FILE.jsonl", "instead of --set: the episodes (fsnav-episodes/1)"},
                    {"--benchmark", "NAME", "the results' label (default: the set, or the file's stem)"},
                    {"--arms", "A,B", "the arms to run (default: arms.yaml's)"},
                    {"--limit", "N", "the first N episodes"},
                    {"--seed", "S", "the run's seed (default 1)"},
                    {"--out", "DIR", "the results folder; rerun to resume (default eval-out)"},
                    {"--shard", "I/N", "the I-th of N shards (default 0/1)"},
                    {"--attach", "DOMAIN", "use the stack already running on DOMAIN"},
                    {"--timeout-s", "S", "an episode's time limit (default: eval.yaml's)"},
                    {"--stack-bin-dir", "DIR", "the services' folder (default: eval.yaml's, else beside fsnav-eval)"},
                    kConfigDir,
                    {"--log-level", "LEVEL", "trace, debug, info (default), warn, error or off", fsnav::log::kLevels}},
          .help = "episodes under each arm: --set NAME, or --buildings DIR --episodes FILE.jsonl"},
         {.name = "merge",
          .operands = {"SHARD.jsonl..."},
          .flags = {{"--out", "FILE", "the merged results"}},
          .required = {"--out"},
          .help = "merge shards' results into one file"},
         {.name = "stats",
          .flags = {kResults, {"--json", "", "print JSON"}, kConfigDir},
          .required = {"--results"},
          .help = "Table 1, Table 2, failure classes, rescan and gate rates"},
         {.name = "report",
          .flags = {kResults, {"--out", "DIR", "the report folder"}, kConfigDir},
          .required = {"--results", "--out"},
          .help = "report.md, report.html and charts"},
         {.name = "audit",
          .flags = {kResults, {"--episode-logs", "DIR", "the episode logs (default: logs/episodes beside the results)"}},
          .required = {"--results"},
          .help = "per-loop triggers, calls, model vs argmax"},
         {.name = "compare",
          .flags = {{"--before", "RUN,...", "the runs before: results files or run folders, one per draw"},
                    {"--after", "RUN,...", "the runs after, in the same order"},
                    {"--arm", "NAME", "the arm compared in both (default full)"},
                    {"--arm-before", "NAME", "instead of --arm: the arm of the runs before"},
                    {"--arm-after", "NAME", "instead of --arm: the arm of the runs after"},
                    {"--json", "", "print JSON"},
                    kConfigDir},
          .required = {"--before", "--after"},
          .help = "paired SR/SPL difference of two runs, pooled over draws"},
         {.name = "help", .help = "print this and exit"}},
    .default_command = "run",
    .notes = "exit status: 0 done, 1 the command failed, 2 a usage error",
};

RunArgs run_args(const CommandLine& line) {
  RunArgs args;
  args.config_dir = line.value_or("--config-dir", args.config_dir);
  args.set = line.value_or("--set", "");
  args.buildings_dir = line.value_or("--buildings", "");
  args.episodes_file = line.value_or("--episodes", "");
  args.benchmark = line.value_or("--benchmark", "");
  args.arms = line.value_or("--arms", "");
  args.limit = static_cast<long>(line.integer("--limit", 1, LONG_MAX).value_or(args.limit));
  args.seed = static_cast<unsigned long long>(line.integer("--seed", 0, LLONG_MAX).value_or(1));
  args.out = line.value_or("--out", args.out);
  args.shard = line.value_or("--shard", args.shard);
  if (const auto domain = line.integer("--attach", 0, 230)) args.attach = static_cast<int>(*domain);
  args.timeout_s = line.number("--timeout-s", NumberRange::AboveZero);
  args.stack_bin_dir = line.value_or("--stack-bin-dir", "");
  args.log_level = line.value_or("--log-level", args.log_level);
  return args;
}

CompareArgs compare_args(const CommandLine& line) {
  CompareArgs args;
  args.config_dir = line.value_or("--config-dir", args.config_dir);
  args.before = split_list(*line.value("--before"));
  args.after = split_list(*line.value("--after"));
  const std::string arm = line.value_or("--arm", "full");
  args.arm_before = line.value_or("--arm-before", arm);
  args.arm_after = line.value_or("--arm-after", arm);
  args.json = line.has("--json");
  return args;
}

// Reads the values (a bad one is a usage error before anything runs), then runs the command.
int run_command(const CommandLine& line) {
  const std::string& command = line.command();
  if (command == "help") {
    std::cout << usage_text(kEval);
    return 0;
  }
  const RunArgs run = command == "run" ? run_args(line) : RunArgs{};
  const std::string results = line.value_or("--results", "");
  const std::string config_dir = line.value_or("--config-dir", "config");
  fsnav::ShutdownSignal::install();
  try {
    fsnav::log::init("fsnav-eval", command == "run" ? run.log_level : "info");
    if (command == "run") return command_run(run);
    if (command == "merge") return command_merge(*line.value("--out"), line.operands());
    if (command == "stats") return command_stats(config_dir, results, line.has("--json"));
    if (command == "report") return command_report(config_dir, results, *line.value("--out"));
    if (command == "compare") return command_compare(compare_args(line));
    return command_audit(results, line.value_or("--episode-logs", ""));
  } catch (const std::invalid_argument& e) {
    // The command's own checks of its arguments (--set with --episodes, a bad --shard).
    std::cerr << "fsnav-eval: " << e.what() << "\n(fsnav-eval --help prints the usage)\n";
    return kUsageExitStatus;
  } catch (const std::exception& e) {
    std::cerr << "fsnav-eval: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

int run_eval_cli(int argc, char** argv) { return run_tool(kEval, argc, argv, run_command); }

}  // namespace fsnav::eval
