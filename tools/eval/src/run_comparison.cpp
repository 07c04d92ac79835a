#include "fsnav/eval/run_comparison.hpp"

#include <spdlog/fmt/fmt.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "fsnav/eval/results_file.hpp"

namespace fsnav::eval {
namespace {

namespace fs = std::filesystem;

using ByEpisode = std::map<std::string, const EpisodeRecord*>;  // benchmark + id -> record

ByEpisode finished_under(const std::vector<EpisodeRecord>& records, const std::string& arm) {
  ByEpisode by_episode;
  for (const auto& r : records)
    if (r.arm == arm && r.ok()) by_episode[r.benchmark + "\n" + r.episode_id] = &r;
  return by_episode;
}

struct DrawRecords {
  ByEpisode before, after;
};

// The episodes finished under both arms in every draw, in a fixed (sorted) order.
std::vector<std::string> common_episodes(const std::vector<DrawRecords>& draws) {
  std::vector<std::string> common;
  for (const auto& [key, record] : draws.front().before) common.push_back(key);
  for (size_t d = 0; d < draws.size(); ++d) {
    std::erase_if(common, [&](const std::string& key) {
      return !draws[d].before.count(key) || !draws[d].after.count(key);
    });
    if (common.empty())
      throw std::invalid_argument(fmt::format("draw {}: no episode finished under both arms (and in the draws before)", d + 1));
  }
  return common;
}

}  // namespace

RunComparison compare_runs(const std::vector<DrawPair>& draws, const std::string& arm_before,
                           const std::string& arm_after, const BootstrapOptions& options) {
  if (draws.empty()) throw std::invalid_argument("no draw to compare");
  std::vector<DrawRecords> indexed;
  for (const auto& d : draws) indexed.push_back({finished_under(d.before, arm_before), finished_under(d.after, arm_after)});
  const std::vector<std::string> episodes = common_episodes(indexed);

  RunComparison c;
  c.arm_before = arm_before;
  c.arm_after = arm_after;
  c.episodes = static_cast<long>(episodes.size());
  c.draws = static_cast<long>(draws.size());
  std::vector<int> summed_difference(episodes.size(), 0);
  double successes_before = 0, successes_after = 0, spl_before = 0, spl_after = 0;
  for (const auto& d : indexed) {
    for (size_t e = 0; e < episodes.size(); ++e) {
      const EpisodeRecord& b = *d.before.at(episodes[e]);
      const EpisodeRecord& a = *d.after.at(episodes[e]);
      summed_difference[e] += int(a.success) - int(b.success);
      successes_before += b.success;
      successes_after += a.success;
      spl_before += b.spl;
      spl_after += a.spl;
      c.gained += !b.success && a.success;
      c.lost += b.success && !a.success;
      c.floor_calls_before += b.counters.floor_calls > 0;
      c.floor_calls_after += a.counters.floor_calls > 0;
    }
  }
  const double pairs = static_cast<double>(c.episodes) * static_cast<double>(c.draws);
  c.sr_before = percent(successes_before, pairs);
  c.sr_after = percent(successes_after, pairs);
  c.spl_before = percent(spl_before, pairs);
  c.spl_after = percent(spl_after, pairs);
  c.delta_sr = c.sr_after - c.sr_before;
  c.ci95 = pooled_bootstrap_ci(summed_difference, c.draws, options);
  c.mcnemar = mcnemar(c.lost, c.gained);
  return c;
}

std::vector<EpisodeRecord> load_run(const std::string& path) {
  if (fs::is_regular_file(path)) return load_results(path).records;
  if (!fs::is_directory(path)) throw std::runtime_error(path + ": no such results file or folder");
  std::vector<std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(path))
    if (entry.is_regular_file() && entry.path().filename() == "episodes.jsonl") files.push_back(entry.path().string());
  if (files.empty()) throw std::runtime_error(path + ": no episodes.jsonl in the folder or below it");
  std::sort(files.begin(), files.end());
  return merge_results(files);
}

std::string format_comparison(const RunComparison& c) {
  return fmt::format(
      "{} episodes x {} draw{}, {} -> {}\n"
      "  SR   {:.1f} -> {:.1f} %   dSR {:+.2f} points, 95 % CI [{:+.2f}, {:+.2f}] (episodes resampled)\n"
      "  SPL  {:.1f} -> {:.1f} %\n"
      "  gained {}, lost {} (episode-draws); McNemar chi2 {:.2f}, p {:.3f}\n"
      "  floor_calls > 0 in {} -> {} of {} episode-draws\n",
      c.episodes, c.draws, c.draws == 1 ? "" : "s", c.arm_before, c.arm_after, c.sr_before, c.sr_after, c.delta_sr,
      c.ci95.lo, c.ci95.hi, c.spl_before, c.spl_after, c.gained, c.lost, c.mcnemar.chi2, c.mcnemar.p,
      c.floor_calls_before, c.floor_calls_after, c.episodes * c.draws);
}

nlohmann::json to_json(const RunComparison& c) {
  return {{"arm_before", c.arm_before},
          {"arm_after", c.arm_after},
          {"episodes", c.episodes},
          {"draws", c.draws},
          {"sr_before", c.sr_before},
          {"sr_after", c.sr_after},
          {"spl_before", c.spl_before},
          {"spl_after", c.spl_after},
          {"delta_sr", c.delta_sr},
          {"ci95_lo", c.ci95.lo},
          {"ci95_hi", c.ci95.hi},
          {"gained", c.gained},
          {"lost", c.lost},
          {"mcnemar_chi2", c.mcnemar.chi2},
          {"mcnemar_p", c.mcnemar.p},
          {"floor_calls_before", c.floor_calls_before},
          {"floor_calls_after", c.floor_calls_after}};
}

}  // namespace fsnav::eval
