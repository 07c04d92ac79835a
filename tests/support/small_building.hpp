#pragma once
// One small generated one-floor building with episodes sampled in it, the farthest first
// (those need deliberation): what the chaos and deploy tests run whole stacks on.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "fsnav/building/building.hpp"
#include "fsnav/eval/episodes.hpp"
#include "fsnav/sim/episode_sampler.hpp"
#include "fsnav/sim/generator.hpp"

namespace fsnav::testing {

struct SmallBuilding {
  std::string building_path;                     // its JSON document, absolute
  std::vector<fsnav::eval::EpisodeEntry> episodes;  // farthest first
};

// Writes the building into `buildings_dir` (a test failure when that fails).
inline void make_small_building(const std::filesystem::path& buildings_dir, SmallBuilding& out) {
  fsnav::sim::GeneratorParams params;
  params.name = "chaos";
  params.seed = 11;
  params.width_m = 14;
  params.depth_m = 10;
  const auto building = fsnav::sim::generate_building(params);
  const auto written = fsnav::building::write_building(building, buildings_dir.string());
  ASSERT_TRUE(written) << written.error();
  out.building_path = written.value();
  auto sampled = fsnav::sim::sample_episodes(building, {"bed", "toilet", "sofa", "tv_monitor", "plant"}, 6, 3);
  ASSERT_FALSE(sampled.empty());
  std::sort(sampled.begin(), sampled.end(), [](const auto& a, const auto& b) { return a.geodesic_m > b.geodesic_m; });
  for (const auto& e : sampled) {
    fsnav::eval::EpisodeEntry entry;
    entry.episode_id = e.episode_id;
    entry.building = e.building;
    entry.building_path = out.building_path;
    entry.goal_category = e.goal_category;
    entry.floor = e.floor;
    entry.x = e.start_x;
    entry.y = e.start_y;
    entry.yaw = e.start_yaw;
    out.episodes.push_back(entry);
  }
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
