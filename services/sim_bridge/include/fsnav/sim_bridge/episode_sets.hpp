#pragma once
// The two built-in benchmark sets (hm3d-like, mp3d-like), generated on demand into a cache
// folder as buildings and an fsnav-episodes/1 file, and the difficulty statistics of an
// episode list.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fsnav/common/config.hpp"
#include "fsnav/common/expected.hpp"
#include "fsnav/episodes/episodes.hpp"

namespace fsnav::sim_bridge {

// Difficulty bins of the geodesic start→goal distance, as reported for ObjectNav val sets.
struct Difficulty {
  std::map<std::string, int> by_bin;  // "easy <4 m", "medium 4-8 m", "hard >=8 m"
  std::map<std::string, int> by_category;
  std::map<int, int> by_floor_count;  // episodes by number of floors of their building
  int cross_floor = 0;                // episodes whose goal category is only on other floors
  double mean_geodesic_m = 0, median_geodesic_m = 0;
  std::string describe() const;
};
Difficulty difficulty_of(const std::vector<episodes::Episode>& episodes, const std::map<std::string, int>& floors_of_building = {});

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

}  // namespace fsnav::sim_bridge
