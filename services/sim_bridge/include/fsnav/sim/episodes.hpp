#pragma once
// Episodes in `fsnav-episodes/1` JSON Lines, the seeded episode sampler (generated or real
// buildings) and the two built-in benchmark sets, generated on demand into a cache folder.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fsnav/building/building.hpp"
#include "fsnav/common/config.hpp"
#include "fsnav/common/expected.hpp"

namespace fsnav::sim {

inline constexpr const char* kEpisodesFormat = "fsnav-episodes/1";

// How an episode is scored, declared by every line (`success_rule`):
//   habitat_view_point  habitat's ObjectNav rule (HM3D, MP3D): STOP within 0.1 m, along
//                       navigable space, of a view point of a goal instance;
//   semexp_footprint    SemExp's Gibson rule: STOP within 1.0 m of a goal footprint.
inline constexpr const char* kRuleViewPoint = "habitat_view_point";
inline constexpr const char* kRuleFootprint = "semexp_footprint";

struct EpisodeRecord {
  std::string episode_id;
  std::string building;
  std::string goal_category;
  int floor = 0;
  double start_x = 0, start_y = 0, start_yaw = 0;
  double geodesic_m = 0;  // shortest path to the success region (extra field; readers may ignore it)
  std::string success_rule = kRuleViewPoint;
  // The goal category exists only on other floors than the start (field `cross_floor`; the
  // benchmark's cross-floor split). Empty for a line written before the field.
  std::optional<bool> cross_floor;
};

// True when the building holds the category, but no box of it stands on `floor`: the
// episode cannot end without a floor change.
bool goal_only_on_other_floors(const building::Building& building, const std::string& category, int floor);

std::string to_json_line(const EpisodeRecord& e);
// Parses one line; the error names the line number and the field.
Expected<EpisodeRecord, std::string> parse_episode_line(const std::string& line, const std::string& source, int line_number);
Expected<std::vector<EpisodeRecord>, std::string> load_episodes(const std::string& path);

// Difficulty bins of the geodesic start→goal distance, as reported for ObjectNav val sets.
struct Difficulty {
  std::map<std::string, int> by_bin;  // "easy <4 m", "medium 4-8 m", "hard >=8 m"
  std::map<std::string, int> by_category;
  std::map<int, int> by_floor_count;  // episodes by number of floors of their building
  int cross_floor = 0;                // episodes whose goal category is only on other floors
  double mean_geodesic_m = 0, median_geodesic_m = 0;
  std::string describe() const;
};
Difficulty difficulty_of(const std::vector<EpisodeRecord>& episodes, const std::map<std::string, int>& floors_of_building = {});

// Samples `count` episodes: a goal category among `categories` present with view points, a
// navigable start with a finite geodesic ≥ 1 m, spread over the difficulty bins (30/40/30 %).
// With `cross_floor_count` < 0 the start is drawn over every floor, so whether the goal is on
// another floor is left to chance (and recorded). Otherwise that many episodes (chosen by
// their own seeded draw) start on a floor without the goal category and the others on a
// floor with it; an episode whose kind the building cannot give is not sampled.
std::vector<EpisodeRecord> sample_episodes(const building::Building& building, const std::vector<std::string>& categories, int count,
                                           uint64_t seed, int cross_floor_count = -1);

// Samples `count` episodes the way SemExp samples Gibson ObjectNav episodes
// (objectgoal_env.py, generate_new_episode): a goal category drawn uniformly among
// `categories` that the building holds and that can be reached and seen, then a start drawn
// uniformly among the navigable cells at least `min_distance_m` of geodesic from that
// category's footprint region (footprint_region, `success_distance_m`), a uniform heading.
// The episodes declare the semexp_footprint rule; geodesic_m is the start's distance to
// success.
std::vector<EpisodeRecord> sample_semexp_episodes(const building::Building& building, const std::vector<std::string>& categories,
                                                  int count, uint64_t seed, double min_distance_m = 0.5,
                                                  double success_distance_m = 1.0);

struct SetInfo {
  std::string name;
  std::string directory;       // <cache>/<name>
  std::vector<std::string> building_paths;
  std::string episodes_path;   // <cache>/<name>/episodes.jsonl
  int episode_count = 0;
  Difficulty difficulty;
  bool from_cache = false;
};

const std::vector<std::string>& builtin_set_names();  // hm3d-like, mp3d-like

// What a built-in set's config (config/sets.yaml, one section per set) may change.
struct SetOptions {
  // Share of the set's episodes whose goal category exists only on other floors than the
  // start, in [0, 1]; at most the share of its episodes in buildings of several floors.
  double cross_floor_share = 0;
  std::string source = "built-in defaults";  // where the options came from, for messages
};
// The documented defaults of a built-in set (the estimates and their sources are in
// docs/sim.md); empty for an unknown set.
std::optional<SetOptions> default_set_options(const std::string& name);
// The set's section of a sets config; keys not given keep the defaults. Throws ConfigError
// naming the file, the key, the value and what is allowed.
SetOptions load_set_options(const Config& config, const std::string& name);

// Generates the set into <cache>/<name> unless a complete copy of this version, made with
// the same options, is there. Options the set cannot meet are refused before anything is
// generated, naming the key, the value and the allowed range.
Expected<SetInfo, std::string> make_builtin_set(const std::string& name, const std::string& cache_dir);
Expected<SetInfo, std::string> make_builtin_set(const std::string& name, const std::string& cache_dir,
                                                const SetOptions& options);

}  // namespace fsnav::sim
