#pragma once
// The subcommands of fsnav-eval. main() parses the command line into these; each returns
// the process exit code and reports problems through spdlog.
#include <optional>
#include <string>
#include <vector>

namespace fsnav::eval {

struct RunArgs {
  std::string config_dir = "config";
  std::string set;            // a built-in set, or:
  std::string buildings_dir;  // with
  std::string episodes_file;
  std::string benchmark;      // label in the results; default: the set name or the file's stem
  std::string arms;           // comma-separated; empty: arms.yaml's default
  long limit = 0;
  unsigned long long seed = 1;
  std::string out = "eval-out";
  std::string shard = "0/1";
  std::optional<int> attach;  // use a stack already running on this domain
  std::optional<double> timeout_s;
  std::string stack_bin_dir;  // the services' folder; empty: eval.yaml's, else next to fsnav-eval
  std::string log_level = "info";
};

int command_run(const RunArgs& args);
int command_merge(const std::string& out, const std::vector<std::string>& inputs);
int command_stats(const std::string& config_dir, const std::string& results, bool json);
int command_report(const std::string& config_dir, const std::string& results, const std::string& out);
// The slow-layer audit table (fsnav/eval/audit.hpp) of a run: its results and the episode logs
// under `episodes_dir` (empty: logs/episodes next to the results file, where `run` puts them).
int command_audit(const std::string& results, const std::string& episodes_dir);

// Run against run, paired by episode (fsnav/eval/run_comparison.hpp): draw k compares
// before[k] with after[k]; each a results file or a run's folder.
struct CompareArgs {
  std::string config_dir = "config";  // eval.yaml's bootstrap settings
  std::vector<std::string> before;
  std::vector<std::string> after;
  std::string arm_before = "full";
  std::string arm_after = "full";
  bool json = false;
};
int command_compare(const CompareArgs& args);

}  // namespace fsnav::eval
