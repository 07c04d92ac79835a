#include "fsnav/eval/stats.hpp"

#include "random_index.hpp"

#include <algorithm>
#include <cstdio>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <stdexcept>
#include <unordered_map>

namespace fsnav::eval {

double percent(double part, double whole) { return whole > 0 ? 100.0 * part / whole : 0.0; }

namespace {

bool is_goal_stop(FailureClass failure) {
  return failure == FailureClass::None || failure == FailureClass::NearMiss || failure == FailureClass::FalsePositive;
}

}  // namespace

std::string stop_distance_bin_label(size_t bin) {
  auto metres = [](double x) {
    char text[16];
    std::snprintf(text, sizeof text, "%g", x);
    return std::string(text);
  };
  if (bin + 1 < kStopDistanceEdges.size())
    return metres(kStopDistanceEdges[bin]) + "-" + metres(kStopDistanceEdges[bin + 1]);
  if (bin + 1 == kStopDistanceEdges.size()) return metres(kStopDistanceEdges.back()) + "+";
  return "other floor";
}

size_t stop_distance_bin(double goal_distance_m) {
  if (!std::isfinite(goal_distance_m)) return kStopDistanceBins - 1;
  size_t bin = 0;
  while (bin + 1 < kStopDistanceEdges.size() && goal_distance_m >= kStopDistanceEdges[bin + 1]) ++bin;
  return bin;
}

double chi2_survival_1dof(double x) {
  if (x <= 0) return 1.0;
  // A chi-square with one degree of freedom is the square of a standard normal.
  return std::erfc(std::sqrt(x / 2.0));
}

McNemarResult mcnemar(long reference_only, long arm_only) {
  McNemarResult result;
  result.reference_only = reference_only;
  result.arm_only = arm_only;
  const long discordant = reference_only + arm_only;
  if (discordant == 0) return result;
  const double corrected = std::abs(static_cast<double>(reference_only - arm_only)) - 1.0;
  result.chi2 = corrected * corrected / static_cast<double>(discordant);
  result.p = chi2_survival_1dof(result.chi2);
  return result;
}

double quantile_sorted(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0;
  const double position = q * static_cast<double>(sorted.size() - 1);
  const size_t below = static_cast<size_t>(std::floor(position));
  const size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

Interval paired_bootstrap_ci(const std::vector<bool>& reference_success, const std::vector<bool>& arm_success,
                             const BootstrapOptions& options) {
  if (reference_success.size() != arm_success.size())
    throw std::invalid_argument("paired bootstrap needs the same episodes under both arms");
  std::vector<int> difference(reference_success.size());
  for (size_t i = 0; i < difference.size(); ++i) difference[i] = int(reference_success[i]) - int(arm_success[i]);
  return pooled_bootstrap_ci(difference, 1, options);
}

Interval pooled_bootstrap_ci(const std::vector<int>& summed_difference, long draws, const BootstrapOptions& options) {
  const size_t n = summed_difference.size();
  if (n == 0 || draws <= 0 || options.resamples <= 0) return {};
  // A resample's difference is the mean over the n episodes drawn, each with all its draws.
  std::mt19937_64 rng(options.seed);
  std::vector<double> means(static_cast<size_t>(options.resamples));
  for (double& mean : means) {
    long sum = 0;
    for (size_t k = 0; k < n; ++k) sum += summed_difference[random_index(rng, n)];
    mean = percent(static_cast<double>(sum), static_cast<double>(n) * static_cast<double>(draws));
  }
  std::sort(means.begin(), means.end());
  return {quantile_sorted(means, 0.025), quantile_sorted(means, 0.975)};
}

ArmSummary summarize(const std::string& arm, const std::vector<EpisodeRecord>& records) {
  ArmSummary s;
  s.arm = arm;
  double successes = 0, spl = 0, calls = 0, img = 0, think = 0, steps = 0;
  double rescan_fired = 0, rescan_yielded = 0, gate_calls = 0, gate_vetoes = 0, gate_fail_open = 0, fallbacks = 0;
  double recalled = 0, recalled_in_sight = 0;
  std::array<double, kFailureClasses.size()> failures{};
  double dts = 0;
  for (const auto& r : records) {
    if (r.arm != arm) continue;
    if (!r.ok()) {
      ++s.errors;
      continue;
    }
    ++s.episodes;
    successes += r.success;
    spl += r.spl;
    calls += static_cast<double>(r.counters.calls);
    img += static_cast<double>(r.counters.image_calls);
    think += r.counters.think_s;
    steps += static_cast<double>(r.steps);
    if (r.failure != FailureClass::None) ++failures[failure_index(r.failure)];
    if (r.end) {
      dts += r.end->dts_m;
      ++s.dts_episodes;
      if (is_goal_stop(r.failure)) ++s.stop_distance[stop_distance_bin(r.end->goal_distance_m)];
    }
    if (r.counters.rescans_fired > 0) {
      ++rescan_fired;
      if (r.counters.rescans_yielding > 0) ++rescan_yielded;
    }
    gate_calls += static_cast<double>(r.counters.gate_calls);
    gate_vetoes += static_cast<double>(r.counters.gate_vetoes);
    gate_fail_open += static_cast<double>(r.counters.gate_fail_open);
    fallbacks += static_cast<double>(r.counters.fallbacks);
    for (const auto& [cause, count] : r.counters.fallback_causes) s.fallback_causes[cause] += count;
    recalled += static_cast<double>(r.counters.recalled_views);
    recalled_in_sight += static_cast<double>(r.counters.recalled_views_in_sight);
  }
  const double n = static_cast<double>(s.episodes);
  s.sr = percent(successes, n);
  s.spl = percent(spl, n);
  if (n > 0) {
    s.calls = calls / n;
    s.img = img / n;
    s.think_s = think / n;
    s.steps = steps / n;
    s.fallbacks = fallbacks / n;
    s.recalled_views = recalled / n;
  }
  s.recall_in_sight = percent(recalled_in_sight, recalled);
  if (s.dts_episodes > 0) s.dts_m = dts / static_cast<double>(s.dts_episodes);
  for (size_t c = 0; c < failures.size(); ++c) s.failure_rate[c] = percent(failures[c], n);
  s.rescan_trigger_rate = percent(rescan_fired, n);
  s.rescan_yield_rate = percent(rescan_yielded, rescan_fired);
  s.gate_veto_rate = percent(gate_vetoes, gate_calls);
  s.gate_fail_open_rate = percent(gate_fail_open, gate_calls);
  return s;
}

Comparison compare(const std::vector<EpisodeRecord>& reference, const std::vector<EpisodeRecord>& arm,
                   const std::string& arm_name, const BootstrapOptions& options) {
  std::unordered_map<std::string, const EpisodeRecord*> reference_by_episode;
  for (const auto& r : reference)
    if (r.ok()) reference_by_episode[r.benchmark + "\n" + r.episode_id] = &r;
  std::vector<bool> reference_success, arm_success;
  std::array<long, kFailureClasses.size()> reference_failures{}, arm_failures{};
  Comparison result;
  result.arm = arm_name;
  long reference_only = 0, arm_only = 0;
  for (const auto& a : arm) {
    if (!a.ok()) continue;
    const auto it = reference_by_episode.find(a.benchmark + "\n" + a.episode_id);
    if (it == reference_by_episode.end()) continue;
    const EpisodeRecord& f = *it->second;
    reference_success.push_back(f.success);
    arm_success.push_back(a.success);
    if (f.success && !a.success) ++reference_only;
    if (!f.success && a.success) ++arm_only;
    if (f.failure != FailureClass::None) ++reference_failures[failure_index(f.failure)];
    if (a.failure != FailureClass::None) ++arm_failures[failure_index(a.failure)];
  }
  result.paired = static_cast<long>(reference_success.size());
  if (result.paired == 0) return result;
  const double n = static_cast<double>(result.paired);
  result.delta_sr = percent(static_cast<double>(reference_only - arm_only), n);
  result.ci95 = paired_bootstrap_ci(reference_success, arm_success, options);
  result.mcnemar = mcnemar(reference_only, arm_only);
  double sum = 0;
  for (size_t c = 0; c < result.failure_delta.size(); ++c) {
    result.failure_delta[c] = percent(static_cast<double>(arm_failures[c] - reference_failures[c]), n);
    sum += result.failure_delta[c];
  }
  // Each episode is a success or exactly one failure class, so the class differences must
  // add up to the SR gap; anything else means a record slipped through with two or none.
  if (std::abs(sum - result.delta_sr) > 1e-9)
    throw std::logic_error("failure decomposition of " + arm_name + " sums to " + std::to_string(sum) +
                           " points, not the SR difference " + std::to_string(result.delta_sr));
  return result;
}

std::vector<std::string> benchmarks_of(const std::vector<EpisodeRecord>& records) {
  std::vector<std::string> names;
  for (const auto& r : records)
    if (std::find(names.begin(), names.end(), r.benchmark) == names.end()) names.push_back(r.benchmark);
  return names;
}

std::vector<EpisodeRecord> of_benchmark(const std::vector<EpisodeRecord>& records, const std::string& benchmark) {
  std::vector<EpisodeRecord> out;
  std::copy_if(records.begin(), records.end(), std::back_inserter(out),
               [&](const EpisodeRecord& r) { return r.benchmark == benchmark; });
  return out;
}

std::vector<EpisodeRecord> of_cross_floor(const std::vector<EpisodeRecord>& records) {
  std::vector<EpisodeRecord> out;
  std::copy_if(records.begin(), records.end(), std::back_inserter(out),
               [](const EpisodeRecord& r) { return r.cross_floor.value_or(false); });
  return out;
}

EpisodeCounts cross_floor_counts(const std::vector<EpisodeRecord>& records) {
  std::map<std::string, std::optional<bool>> by_episode;
  for (const auto& r : records) {
    auto& known = by_episode[r.episode_id];
    if (r.cross_floor) known = r.cross_floor;
  }
  EpisodeCounts counts;
  counts.episodes = static_cast<long>(by_episode.size());
  for (const auto& [id, cross] : by_episode) {
    counts.cross_floor += cross.value_or(false) ? 1 : 0;
    counts.unrecorded += cross ? 0 : 1;
  }
  return counts;
}

Statistics compute_statistics(const std::vector<EpisodeRecord>& records, const std::vector<std::string>& arm_order,
                              const BootstrapOptions& options) {
  std::vector<std::string> arms;
  for (const auto& name : arm_order)
    if (std::any_of(records.begin(), records.end(), [&](const EpisodeRecord& r) { return r.arm == name; }))
      arms.push_back(name);
  for (const auto& r : records)
    if (std::find(arms.begin(), arms.end(), r.arm) == arms.end()) arms.push_back(r.arm);

  std::map<std::string, std::vector<EpisodeRecord>> by_arm;
  for (const auto& r : records) by_arm[r.arm].push_back(r);

  Statistics statistics;
  std::set<std::string> rules;
  for (const auto& r : records) rules.insert(r.success_rule.empty() ? "unrecorded" : r.success_rule);
  statistics.success_rules.assign(rules.begin(), rules.end());
  for (const auto& arm : arms) statistics.arms.push_back(summarize(arm, by_arm[arm]));
  const auto reference = by_arm.find(kReferenceArm);
  if (reference == by_arm.end()) return statistics;
  for (const auto& arm : arms)
    if (arm != kReferenceArm) statistics.comparisons.push_back(compare(reference->second, by_arm[arm], arm, options));
  return statistics;
}

nlohmann::json to_json(const Statistics& statistics) {
  using nlohmann::json;
  json arms = json::object();
  for (const auto& s : statistics.arms) {
    json failure_rates = json::object();
    for (size_t c = 0; c < kFailureClasses.size(); ++c) failure_rates[to_string(kFailureClasses[c])] = s.failure_rate[c];
    json stop_distance = json::object();
    for (size_t bin = 0; bin < kStopDistanceBins; ++bin) stop_distance[stop_distance_bin_label(bin)] = s.stop_distance[bin];
    arms[s.arm] = json{{"episodes", s.episodes},
                       {"errors", s.errors},
                       {"sr", s.sr},
                       {"spl", s.spl},
                       {"dts_m", s.dts_episodes > 0 ? json(s.dts_m) : json(nullptr)},
                       {"dts_episodes", s.dts_episodes},
                       {"stop_goal_distance", stop_distance},
                       {"calls", s.calls},
                       {"img", s.img},
                       {"think_s", s.think_s},
                       {"steps", s.steps},
                       {"failure_rates", failure_rates},
                       {"rescan_trigger_rate", s.rescan_trigger_rate},
                       {"rescan_yield_rate", s.rescan_yield_rate},
                       {"gate_veto_rate", s.gate_veto_rate},
                       {"gate_fail_open_rate", s.gate_fail_open_rate},
                       {"fallbacks", s.fallbacks},
                       {"fallback_causes", s.fallback_causes},
                       {"recalled_views", s.recalled_views},
                       {"recall_in_sight", s.recall_in_sight}};
  }
  for (const auto& c : statistics.comparisons) {
    json& arm = arms[c.arm];
    json classes = json::object();
    for (size_t k = 0; k < kFailureClasses.size(); ++k) classes[to_string(kFailureClasses[k])] = c.failure_delta[k];
    arm["paired_episodes"] = c.paired;
    arm["delta_sr"] = c.delta_sr;
    arm["ci95_lo"] = c.ci95.lo;
    arm["ci95_hi"] = c.ci95.hi;
    arm["mcnemar_chi2"] = c.mcnemar.chi2;
    arm["mcnemar_p"] = c.mcnemar.p;
    arm["mcnemar_b"] = c.mcnemar.reference_only;
    arm["mcnemar_c"] = c.mcnemar.arm_only;
    arm["failure_classes"] = classes;
  }
  return json{{"reference", kReferenceArm}, {"success_rules", statistics.success_rules}, {"arms", arms}};
}

}  // namespace fsnav::eval
