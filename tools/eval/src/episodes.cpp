#include "fsnav/eval/episodes.hpp"

#include "random_index.hpp"

#include <algorithm>
#include <filesystem>
#include <numeric>
#include <random>

#include "fsnav/episodes/episodes.hpp"

namespace fsnav::eval {

namespace fs = std::filesystem;

namespace {

std::string find_building(const std::string& buildings_dir, const std::string& name) {
  const fs::path dir(buildings_dir);
  for (const fs::path& candidate : {dir / (name + ".json"), dir / name / (name + ".json"), dir / name}) {
    if (candidate.extension() == ".json" && fs::is_regular_file(candidate))
      return fs::absolute(candidate).lexically_normal().string();
  }
  return {};
}

}  // namespace

std::vector<EpisodeEntry> load_episodes(const std::string& episodes_path, const std::string& buildings_dir) {
  std::vector<EpisodeEntry> entries;
  try {
    episodes::for_each_episode(episodes_path, [&](const episodes::Episode& e, const std::string& where) {
      if (!entries.empty() && e.success_rule != entries.front().success_rule)
        throw EpisodeFileError(where + ": field 'success_rule' is \"" + e.success_rule + "\" but the first episode's is \"" +
                               entries.front().success_rule + "\" (a line without it means " + kRuleViewPoint +
                               "): one run is scored by one rule, so split the file by rule");
      EpisodeEntry entry{e.episode_id, e.building, find_building(buildings_dir, e.building), e.goal_category, e.floor,
                         e.start_x, e.start_y, e.start_yaw, e.success_rule, e.cross_floor};
      if (entry.building_path.empty())
        throw EpisodeFileError(where + ": field 'building' names \"" + e.building + "\", which is neither " + buildings_dir +
                               "/" + e.building + ".json nor " + buildings_dir + "/" + e.building + "/" + e.building + ".json");
      entries.push_back(std::move(entry));
    });
  } catch (const json_fields::FieldError& e) {
    throw EpisodeFileError(e.what());
  }
  if (entries.empty()) throw EpisodeFileError(episodes_path + ": holds no episodes");
  return entries;
}

std::vector<EpisodeEntry> seeded_subset(const std::vector<EpisodeEntry>& episodes, long limit, uint64_t seed) {
  if (limit <= 0 || static_cast<size_t>(limit) >= episodes.size()) return episodes;
  std::vector<size_t> order(episodes.size());
  std::iota(order.begin(), order.end(), 0);
  // Fisher-Yates with our own index draw (std::shuffle differs between libraries).
  std::mt19937_64 rng(seed);
  for (size_t i = order.size() - 1; i > 0; --i) {
    const size_t j = static_cast<size_t>(random_index(rng, i + 1));
    std::swap(order[i], order[j]);
  }
  order.resize(static_cast<size_t>(limit));
  std::sort(order.begin(), order.end());
  std::vector<EpisodeEntry> subset;
  for (size_t i : order) subset.push_back(episodes[i]);
  return subset;
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard shard;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    size_t used = 0;
    shard.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("index");
    const std::string count = text.substr(slash + 1);
    shard.count = std::stoi(count, &used);
    if (used != count.size()) throw std::invalid_argument("count");
  } catch (const std::exception&) {
    throw std::invalid_argument("--shard \"" + text + "\": expected i/N, for example 0/4");
  }
  if (shard.count < 1 || shard.index < 0 || shard.index >= shard.count)
    throw std::invalid_argument("--shard \"" + text + "\": needs N >= 1 and 0 <= i < N");
  return shard;
}

std::vector<EpisodeEntry> shard_of(const std::vector<EpisodeEntry>& episodes, const Shard& shard) {
  std::vector<EpisodeEntry> part;
  for (size_t k = 0; k < episodes.size(); ++k)
    if (static_cast<int>(k % static_cast<size_t>(shard.count)) == shard.index) part.push_back(episodes[k]);
  return part;
}

uint64_t episode_seed(uint64_t run_seed, const std::string& episode_id) {
  // FNV-1a of the id, mixed with the run seed by SplitMix64's finaliser.
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : episode_id) h = (h ^ c) * 1099511628211ull;
  uint64_t z = h ^ (run_seed + 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace fsnav::eval
