#pragma once
// One small generated one-floor building with episodes sampled in it, the farthest first
// (those need deliberation): what the chaos and deploy tests and the fallback bench run whole
// stacks on.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "fsnav/building/building.hpp"
#include "fsnav/eval/episodes.hpp"
#include "fsnav/sim_bridge/episode_sampler.hpp"
#include "fsnav/sim_bridge/generator.hpp"

namespace fsnav::testing {

struct SmallBuilding {
  std::string building_path;                     // its JSON document, absolute
  std::vector<fsnav::eval::EpisodeEntry> episodes;  // farthest first
};

// Generates the building `name` (always the same 14 x 10 m floor), writes it into
// `buildings_dir` and samples up to `episodes` episodes in it; throws std::runtime_error when
// the building cannot be written or holds no episode. Tests and benches share it.
inline SmallBuilding make_small_building(const std::filesystem::path& buildings_dir, const std::string& name = "chaos",
                                         int episodes = 6) {
  fsnav::sim_bridge::GeneratorParams params;
  params.name = name;
  params.seed = 11;
  params.width_m = 14;
  params.depth_m = 10;
  const auto building = fsnav::sim_bridge::generate_building(params);
  const auto written = fsnav::building::write_building(building, buildings_dir.string());
  if (!written) throw std::runtime_error(written.error());
  auto sampled = fsnav::sim_bridge::sample_episodes(building, {"bed", "toilet", "sofa", "tv_monitor", "plant"}, episodes, 3);
  if (sampled.empty()) throw std::runtime_error("the generated building " + name + " has no episode");
  std::sort(sampled.begin(), sampled.end(), [](const auto& a, const auto& b) { return a.geodesic_m > b.geodesic_m; });
  SmallBuilding out;
  out.building_path = written.value();
  for (const auto& e : sampled)
    out.episodes.push_back({e.episode_id, e.building, out.building_path, e.goal_category, e.floor, e.start_x,
                            e.start_y, e.start_yaw});
  return out;
}

// The episodes as an fsnav-episodes/1 file, for a real `fsnav-eval run`.
inline void write_episodes_file(const std::filesystem::path& file,
                                const std::vector<fsnav::eval::EpisodeEntry>& episodes) {
  std::ofstream out(file);
  for (const auto& e : episodes) {
    out << nlohmann::json{{"format", "fsnav-episodes/1"}, {"episode_id", e.episode_id}, {"building", e.building},
                          {"goal_category", e.goal_category}, {"floor", e.floor}, {"start_m", {e.x, e.y}},
                          {"start_yaw_rad", e.yaw}}
               .dump()
        << "\n";
  }
}

}  // namespace fsnav::testing
