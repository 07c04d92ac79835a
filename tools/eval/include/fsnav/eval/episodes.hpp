#pragma once
// The episodes of a run: an fsnav-episodes/1 file (read by libs/episodes) with each
// building resolved, and the seeded, sharded selection of the episodes a run executes.
// Every arm runs the same selection.
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "fsnav/eval/record.hpp"

namespace fsnav::eval {

struct EpisodeEntry {
  std::string episode_id;
  std::string building;       // the building's name, as the episode file gives it
  std::string building_path;  // its JSON document, absolute
  std::string goal_category;
  int floor = 0;
  double x = 0, y = 0, yaw = 0;
  // How the sim scores it (record.hpp kRuleViewPoint, kRuleFootprint). A line without
  // `success_rule` is habitat_view_point: the rule every fsnav-episodes/1 file was scored by
  // before the field existed.
  std::string success_rule = kRuleViewPoint;
  // The goal category exists only on other floors than the start (`cross_floor`, written by
  // the sim's sampler); empty for files without the field.
  std::optional<bool> cross_floor;
};

class EpisodeFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Reads an episode file; each building is found as <buildings_dir>/<name>.json or
// <buildings_dir>/<name>/<name>.json. Throws EpisodeFileError naming file, line and field
// (a malformed line, as episodes::parse_episode_line words it; a building not found), also
// when the lines declare different success rules: a run is scored by one rule, and its
// report states it; and for a file without episodes.
std::vector<EpisodeEntry> load_episodes(const std::string& episodes_path, const std::string& buildings_dir);

// `limit` episodes drawn without replacement by `seed`, kept in file order; all when
// limit <= 0 or limit >= the number of episodes.
std::vector<EpisodeEntry> seeded_subset(const std::vector<EpisodeEntry>& episodes, long limit, uint64_t seed);

struct Shard {
  int index = 0;
  int count = 1;
};
// Parses "i/N" with 0 <= i < N; throws std::invalid_argument naming the text.
Shard parse_shard(const std::string& text);
// Episode k of the selection belongs to shard k mod N: shards are disjoint and together
// hold every episode, whatever N is.
std::vector<EpisodeEntry> shard_of(const std::vector<EpisodeEntry>& episodes, const Shard& shard);

// The sim seed of an episode: the same under every arm (so arms are paired on identical
// perception noise), different between episodes and between run seeds.
uint64_t episode_seed(uint64_t run_seed, const std::string& episode_id);

}  // namespace fsnav::eval
