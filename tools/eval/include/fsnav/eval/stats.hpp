#pragma once
// The paper's statistics over results records, as pure functions: SR, SPL, Calls, Img,
// Think per arm; paired bootstrap CI and McNemar's test of each arm against the reference
// (full); the failure-class decomposition of each gap; rescan and gate rates.
// Rates and SR differences are in percentage points.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "fsnav/eval/record.hpp"

namespace fsnav::eval {

inline constexpr const char* kReferenceArm = "full";

// Bins of the distance from a goal STOP (success, near miss, false positive) to the nearest
// goal box on the robot's floor, in metres: [0, 0.5), [0.5, 1), ..., [5, inf), and a last
// bin for STOPs on a floor without a goal box.
inline constexpr std::array<double, 7> kStopDistanceEdges{0.0, 0.5, 1.0, 1.5, 2.0, 3.0, 5.0};
inline constexpr size_t kStopDistanceBins = kStopDistanceEdges.size() + 1;
// "0-0.5", ..., "5+", "other floor"
std::string stop_distance_bin_label(size_t bin);
size_t stop_distance_bin(double goal_distance_m);

struct ArmSummary {
  std::string arm;
  long episodes = 0;  // finished episodes (error lines excluded)
  long errors = 0;
  double sr = 0;      // %
  double spl = 0;     // %
  double calls = 0;   // per episode
  double img = 0;     // image-bearing calls per episode
  double think_s = 0; // per episode
  double steps = 0;   // per episode
  std::array<double, kFailureClasses.size()> failure_rate{};  // % of episodes per class, order of kFailureClasses
  // Mean distance to success (m) over the episodes whose records carry it (dts_episodes of
  // them; older files carry none).
  double dts_m = 0;
  long dts_episodes = 0;
  std::array<long, kStopDistanceBins> stop_distance{};  // goal STOPs per stop_distance_bin
  double rescan_trigger_rate = 0;  // % of episodes where a rescan fired
  double rescan_yield_rate = 0;    // % of those where one yielded a target
  double gate_veto_rate = 0;       // % of gate decisions that vetoed the candidate
  double gate_fail_open_rate = 0;  // % of gate decisions that failed open
  double fallbacks = 0;                         // slow-layer decisions ending in the base, per episode
  std::map<std::string, long> fallback_causes;  // their totals by cause
  double recalled_views = 0;       // per episode (the sim's recall audit)
  double recall_in_sight = 0;      // % of the recalled views that show their query point
};

struct McNemarResult {
  long reference_only = 0;  // b: the reference succeeded, the arm failed
  long arm_only = 0;        // c: the arm succeeded, the reference failed
  double chi2 = 0;
  double p = 1;
};

struct Interval {
  double lo = 0;
  double hi = 0;
};

struct Comparison {
  std::string arm;
  long paired = 0;      // episodes finished under both arms
  double delta_sr = 0;  // reference SR minus arm SR on the paired episodes: > 0 when the arm loses
  Interval ci95;
  McNemarResult mcnemar;
  // Per failure class (order of kFailureClasses): arm rate minus reference rate. They sum
  // to delta_sr.
  std::array<double, kFailureClasses.size()> failure_delta{};
};

struct BootstrapOptions {
  int resamples = 10000;
  uint64_t seed = 1;
};

struct Statistics {
  // The success rules the records were scored by, sorted; "unrecorded" for records older
  // than the field. More than one only when results of different sets were merged.
  std::vector<std::string> success_rules;
  std::vector<ArmSummary> arms;
  std::vector<Comparison> comparisons;  // one per arm other than the reference, when it ran
};

// 100 part / whole; 0 for an empty whole.
double percent(double part, double whole);
// Survival function of the chi-square distribution with one degree of freedom.
double chi2_survival_1dof(double x);
// McNemar's chi-square with continuity correction, (|b - c| - 1)^2 / (b + c), as R's
// mcnemar.test computes it; b + c = 0 gives chi2 0 and p 1.
McNemarResult mcnemar(long reference_only, long arm_only);
// Percentile 95% interval of the paired SR difference (reference minus arm, points) over
// `resamples` resamples of the episodes with replacement; deterministic for a seed.
Interval paired_bootstrap_ci(const std::vector<bool>& reference_success, const std::vector<bool>& arm_success,
                             const BootstrapOptions& options);
// The same over draws pooled (fsnav/eval/run_comparison.hpp): per episode the sum of its
// differences (each in {-1, 0, 1}) over `draws` draws; a resample of the episodes gives the
// mean difference per episode-draw, in points. paired_bootstrap_ci is the case of one draw.
Interval pooled_bootstrap_ci(const std::vector<int>& summed_difference, long draws, const BootstrapOptions& options);
// Quantile of sorted values by linear interpolation between order statistics (R type 7).
double quantile_sorted(const std::vector<double>& sorted, double q);

ArmSummary summarize(const std::string& arm, const std::vector<EpisodeRecord>& records);
// Pairs the two arms by episode id; throws std::logic_error if the per-class differences do
// not sum to the SR difference (they must, as every episode is a success or one class).
Comparison compare(const std::vector<EpisodeRecord>& reference, const std::vector<EpisodeRecord>& arm,
                   const std::string& arm_name, const BootstrapOptions& options);

// Everything, per arm in `arm_order` (arms not listed follow in order of appearance).
Statistics compute_statistics(const std::vector<EpisodeRecord>& records, const std::vector<std::string>& arm_order,
                              const BootstrapOptions& options);

// Benchmarks in order of appearance; records of one benchmark.
std::vector<std::string> benchmarks_of(const std::vector<EpisodeRecord>& records);
std::vector<EpisodeRecord> of_benchmark(const std::vector<EpisodeRecord>& records, const std::string& benchmark);

// The cross-floor split: records whose episode's goal category exists only on other floors
// than the start (records that do not say are in no split).
inline constexpr const char* kCrossFloorSplit = "cross-floor";
std::vector<EpisodeRecord> of_cross_floor(const std::vector<EpisodeRecord>& records);
struct EpisodeCounts {
  long episodes = 0;     // distinct episode ids
  long cross_floor = 0;  // of them in the cross-floor split
  long unrecorded = 0;   // of them whose records do not say
};
EpisodeCounts cross_floor_counts(const std::vector<EpisodeRecord>& records);

// {"success_rules": [...], "arms": {name: {sr, spl, dts_m, calls, img, think_s, ...,
// failure_rates, stop_goal_distance, and against full: delta_sr, ci95_lo, ci95_hi,
// mcnemar_chi2, mcnemar_p, failure_classes}}}.
nlohmann::json to_json(const Statistics& statistics);

}  // namespace fsnav::eval
