#pragma once
// Two runs of the same episodes compared episode by episode: code before and after a change,
// or two arms of one run. A change is judged over several draws (the same episodes under
// other VLM seeds), pooled: each draw is one (before, after) pair of runs, an episode counts
// once per draw, and the bootstrap resamples episodes, so an episode's draws stay together
// (they are not independent of each other). One draw is the ordinary paired comparison.
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "fsnav/eval/record.hpp"
#include "fsnav/eval/stats.hpp"

namespace fsnav::eval {

// One draw: the records of the run before and of the run after (every arm they hold).
struct DrawPair {
  std::vector<EpisodeRecord> before;
  std::vector<EpisodeRecord> after;
};

struct RunComparison {
  std::string arm_before;
  std::string arm_after;
  long episodes = 0;  // finished under both arms in every draw (the pairs compared)
  long draws = 0;
  double sr_before = 0, sr_after = 0;    // %, over episodes x draws
  double spl_before = 0, spl_after = 0;  // %
  double delta_sr = 0;                   // after minus before, points
  Interval ci95;                         // of delta_sr, episodes resampled
  // Over the episode-draw pairs: gained = failed before and succeeded after, lost = the
  // reverse; McNemar's test on them, as `stats` computes it (continuity-corrected chi-square).
  // With more than one draw an episode's draws count as separate pairs, which they are not
  // quite: the bootstrap interval is the one to trust.
  long gained = 0;
  long lost = 0;
  McNemarResult mcnemar;
  long floor_calls_before = 0, floor_calls_after = 0;  // episode-draws with an inter-floor call
};

// Throws std::invalid_argument when no draw is given, and when no episode is finished under
// both arms in every draw (the arm names, a wrong folder: the message says which draw is empty).
RunComparison compare_runs(const std::vector<DrawPair>& draws, const std::string& arm_before,
                           const std::string& arm_after, const BootstrapOptions& options);

// The records of a run: a results file, or a folder and every episodes.jsonl below it (the
// shards of one run). Throws naming the path when there is no such file or folder, or the
// folder holds no results file.
std::vector<EpisodeRecord> load_run(const std::string& path);

// "400 episodes x 2 draws, full -> full" and a line each for SR (with the difference and its
// interval), SPL, gained/lost with McNemar, and the episode-draws with a floor call.
std::string format_comparison(const RunComparison& comparison);
nlohmann::json to_json(const RunComparison& comparison);

}  // namespace fsnav::eval
