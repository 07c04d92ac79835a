#pragma once
// The run loop: every selected episode under every selected arm, one at a time, each
// outcome appended to the results file as it arrives. Records already in the file are
// skipped, so a killed run resumes where it stopped and records nothing twice. How an
// episode executes (a DDS stack, a fake in tests) is behind EpisodeExecutor.
#include <cstdint>
#include <functional>
#include <set>
#include <string>
#include <vector>

#include "fsnav/eval/arms.hpp"
#include "fsnav/eval/episodes.hpp"
#include "fsnav/eval/record.hpp"
#include "fsnav/eval/results_file.hpp"

namespace fsnav::eval {

struct EpisodeRequest {
  std::string stack_episode_id;  // "<arm>/<episode_id>": unique per arm run
  std::string run_id;
  const Arm* arm = nullptr;
  const EpisodeEntry* episode = nullptr;
  int max_steps = 500;
  uint64_t seed = 0;
};

struct EpisodeOutcome {
  std::string error;         // empty: the episode finished and the fields below hold
  bool interrupted = false;  // shutdown was asked for: nothing is recorded, a resume reruns it
  bool success = false;
  double spl = 0;
  long steps = 0;
  double path_length_m = 0;
  double geodesic_m = 0;
  FailureClass failure = FailureClass::None;
  RecordCounters counters;
  EndState end;
  std::string success_rule;  // the rule the sim scored by
};

class EpisodeExecutor {
 public:
  virtual ~EpisodeExecutor() = default;
  virtual EpisodeOutcome execute(const EpisodeRequest& request) = 0;
};

struct RunPlan {
  std::string benchmark;
  std::vector<EpisodeEntry> episodes;
  std::vector<Arm> arms;
  std::string run_id;
  uint64_t seed = 0;
  int max_steps = 500;
};

// Throws std::invalid_argument when an id would not fit the IDL's bounded strings.
void validate_plan(const RunPlan& plan);

struct Progress {
  long done = 0;  // records in the file, including those of an earlier, resumed run
  long total = 0;
  long finished = 0;   // of this invocation's executions, those that finished
  long successes = 0;
  long steps = 0;
  double elapsed_s = 0;  // this invocation
  long executed = 0;     // this invocation
};
// "  42/700 episodes  SR 61.9%  1234 steps/s  ETA 0:12:31"
std::string format_progress(const Progress& progress);

struct RunTally {
  long executed = 0;
  long skipped = 0;  // already recorded
  long errors = 0;
  bool interrupted = false;
};

RunTally run_episodes(const RunPlan& plan, const std::set<std::string>& recorded_keys, EpisodeExecutor& executor,
                      ResultsWriter& writer, const std::function<void(const Progress&)>& on_progress,
                      const std::function<bool()>& stop_requested);

// What fixes a run's episode selection. A resumed run must match the one that started the
// output directory, or its results would mix two selections.
struct RunManifest {
  std::string benchmark;
  std::string episodes_source;
  uint64_t seed = 0;
  long limit = 0;
  std::string shard;
  int max_steps = 500;
  std::string success_rule = kRuleViewPoint;  // the episode set's (load_episodes: one per set)
};
// Writes <out_dir>/run.json, or checks it against an existing one; throws
// std::runtime_error naming the field that differs, with both values. A run.json without
// success_rule was written before the rule was declared, when every run was scored by
// habitat_view_point.
void check_or_write_manifest(const std::string& out_dir, const RunManifest& manifest);

}  // namespace fsnav::eval
