#pragma once
// One line of a results file: the outcome of one episode under one arm (or the error that
// kept it from finishing). Lines are JSON objects; parsing names the source and the line.
#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "fsnav/episodes/episodes.hpp"

namespace fsnav::eval {

// The failure classes of DESIGN.md §6 and near_miss (a failed goal STOP within 2 x the
// success distance of a goal box: docs/evaluation.md), plus success (None). Same order as
// the IDL; kFailureClasses is the order tables show them in.
enum class FailureClass { None, FalsePositive, FalseNegative, NoFrontier, StepOut, NearMiss };
inline constexpr std::array<FailureClass, 5> kFailureClasses{FailureClass::FalsePositive, FailureClass::NearMiss,
                                                             FailureClass::FalseNegative, FailureClass::NoFrontier,
                                                             FailureClass::StepOut};
const char* to_string(FailureClass failure);
std::optional<FailureClass> failure_from_string(const std::string& text);
// The position of a failure class in kFailureClasses (not for None).
size_t failure_index(FailureClass failure);

// The success rules an episode set may declare (fsnav-episodes/1 `success_rule`).
using episodes::is_success_rule;
using episodes::kRuleFootprint;
using episodes::kRuleViewPoint;

// Where and how an episode ended, as the sim measured it (absent from records written
// before these were recorded).
struct EndState {
  double dts_m = 0;                     // distance to success: 0 on success, else geodesic to the success region
  std::array<double, 3> pose{};         // [x, y, yaw], metres and radians
  int floor = 0;
  // Euclidean, end position to the nearest goal box on `floor`; infinite when that floor
  // holds none (JSON null).
  double goal_distance_m = 0;
};

// Cumulative slow-layer counters of one episode (IDL EpisodeCounters).
struct RecordCounters {
  long calls = 0;
  long image_calls = 0;
  double think_s = 0;
  long gate_calls = 0;
  long gate_vetoes = 0;
  long gate_fail_open = 0;
  long floor_calls = 0;
  long rescans_fired = 0;
  long rescans_yielding = 0;
  long triggers = 0;
  long fallbacks = 0;
  // Non-zero counts by cause name (the IDL FallbackCause names but "none"); they sum to
  // fallbacks. Empty in files written before the causes were recorded.
  std::map<std::string, long> fallback_causes;
  // The sim's recall audit (EpisodeResult.recalls): keyframes memory RETRIEVE replies recalled,
  // and of those the ones whose pose sees the query point. 0 in files written before it.
  long recalled_views = 0;
  long recalled_views_in_sight = 0;
};

struct EpisodeRecord {
  std::string episode_id;  // the benchmark's id, without the arm prefix
  std::string arm;
  std::string benchmark;
  std::string building;
  std::string goal;
  unsigned long long seed = 0;
  double wall_s = 0;
  // Empty when the episode finished; otherwise why it did not (timeout, stack error). An
  // error line carries no outcome and is left out of the statistics, but it is never lost.
  std::string error;
  bool success = false;
  double spl = 0;  // fraction in [0, 1]
  long steps = 0;
  double path_length_m = 0;
  double geodesic_m = 0;
  FailureClass failure = FailureClass::None;
  RecordCounters counters;
  std::optional<EndState> end;  // dts_m, end_pose, end_floor, goal_distance_m
  std::string success_rule;     // the rule it was scored by; empty in older files
  // The episode's goal category exists only on other floors than its start (the episode
  // file's `cross_floor`; the report's cross-floor split). Empty when the file did not say.
  std::optional<bool> cross_floor;

  bool ok() const { return error.empty(); }
  // Identifies the record within a run: episode and arm.
  std::string key() const { return arm + "/" + episode_id; }
};

class RecordError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string to_json_line(const EpisodeRecord& record);  // no trailing newline
// Throws RecordError naming `where` (e.g. "results.jsonl:12") and the offending field.
EpisodeRecord parse_record(const std::string& line, const std::string& where);

}  // namespace fsnav::eval
