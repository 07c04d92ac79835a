#pragma once
// Small hand-made buildings for the sim tests.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "fsnav/building/building.hpp"
#include "fsnav/common/dds/reader.hpp"
#include "fsnav/common/dds/sample.hpp"
#include "fsnav/common/image.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/sim_bridge/episode_sampler.hpp"
#include "fsnav/sim_bridge/generator.hpp"
#include "support/temp_dir.hpp"

namespace fsnav::sim_bridge::testing {

// The generator's smallest building: one 12 m × 8 m floor, a corridor with rooms on both sides.
inline building::Building small_generated_building(const std::string& name, uint64_t seed) {
  GeneratorParams g;
  g.name = name;
  g.seed = seed;
  g.floors = 1;
  g.width_m = 12;
  g.depth_m = 8;
  return generate_building(g);
}

// One floor, `width_m` × `depth_m` at the origin, 5 cm cells: a one-cell solid wall around
// the border and a navigable interior `margin_cells` away from it.
inline building::Building box_room(double width_m, double depth_m, int margin_cells = 0) {
  building::Building b;
  b.name = "room";
  b.resolution_m = 0.05;
  b.wall_height_m = 2.5;
  building::Floor f;
  f.index = 0;
  f.grid = GridTransform{0.0, 0.0, 0.05};
  const int rows = static_cast<int>(std::lround(depth_m / 0.05)), cols = static_cast<int>(std::lround(width_m / 0.05));
  f.navigable = building::make_mask(rows, cols, 0);
  f.solid = building::make_mask(rows, cols, 0);
  f.rooms = building::make_mask(rows, cols, 0);
  f.room_types = {"none"};
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const int edge = std::min({r, c, rows - 1 - r, cols - 1 - c});
      if (edge == 0) f.solid.at(r, c) = 1;
      if (edge > margin_cells) f.navigable.at(r, c) = 1;
    }
  b.floors.push_back(std::move(f));
  building::derive_masks(b);
  return b;
}

// A 6 × 1.2 m corridor with a bed filling its far end (x ≥ 5), in sight all along: view
// points from x = 4.0 (cell centre 4.025, 0.975 m from the bed).
inline building::Building corridor_with_bed() {
  building::Building b = box_room(6.0, 1.2);
  b.objects.push_back({1, "bed", 0, 5.0, 0.05, 5.95, 1.15, 0.0, 0.6});
  for (int r = 0; r < b.floors[0].rows(); ++r)
    for (int c = 100; c < b.floors[0].cols(); ++c) b.floors[0].navigable.at(r, c) = 0;
  building::derive_masks(b);
  return b;
}

// Two floors 3 m apart joined by a ramp from (1, 1) up to (4, 1).
inline building::Building two_floors() {
  building::Building b = box_room(6.0, 2.0, 2);
  building::Floor upper = b.floors[0];
  upper.index = 1;
  upper.elevation_m = 3.0;
  b.floors.push_back(upper);
  b.stairs.push_back({1, 0, 1, 1.0, 1.0, 4.0, 1.0, 1.0});
  building::derive_masks(b);
  return b;
}

using fsnav::testing::TempDir;
using fsnav::testing::write_text;

// A generated 14 m × 10 m building written to `dir` (a sim process loads it by path) and its
// first sampled episode.
struct WrittenBuilding {
  std::string path;
  episodes::Episode episode;
};
inline WrittenBuilding write_generated_building(const TempDir& dir, const std::string& name,
                                                const std::vector<std::string>& categories) {
  GeneratorParams g;
  g.name = name;
  g.seed = 5;
  g.width_m = 14;
  g.depth_m = 10;
  auto path = building::write_building(generate_building(g), dir.str());
  if (!path) throw std::runtime_error(path.error());
  auto b = building::load_building(*path);
  if (!b) throw std::runtime_error(b.error());
  const auto sampled = sample_episodes(*b, categories, 1, 3);
  if (sampled.size() != 1) throw std::runtime_error("no episode sampled in " + *path);
  return {*path, sampled[0]};
}

// The spec of a scripted episode `id` of run `run_id` from `w`'s episode.
inline dds::Sample<fsnav_msg_EpisodeSpec> scripted_spec(const WrittenBuilding& w, const std::string& id,
                                                        const std::string& run_id) {
  dds::Sample<fsnav_msg_EpisodeSpec> spec;
  dds::assign(spec->episode_id, id);
  dds::assign(spec->run_id, run_id);
  dds::assign(spec->arm, "scripted");
  dds::assign(spec->building, w.path);
  dds::assign(spec->goal_category, w.episode.goal_category);
  spec->floor = w.episode.floor;
  spec->start = fsnav_msg_OdomPose{w.episode.start_x, w.episode.start_y, 0, w.episode.start_yaw};
  spec->max_steps = 500;
  spec->seed = 1234;
  return spec;
}

// The sample of episode `id`, step `step`, from `reader` (observations or perception frames),
// waiting up to 20 s.
template <class T>
std::optional<dds::Sample<T>> wait_step(dds::Reader<T>& reader, const std::string& id, int step) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < until) {
    reader.wait(std::chrono::milliseconds(50));
    for (auto& r : reader.take_all())
      if (id == r.data->episode_id && r.data->step == step) return std::move(r.data);
  }
  return std::nullopt;
}

// sim_bridge.yaml for a sim under test: a 160×120 camera (fast), re-sends after 0.5 s.
inline std::string small_sim_config(const std::string& rgb_delivery, const std::string& cache_dir) {
  return "mode: fast\nactuation_s: 0.25\ncamera: {width: 160, height: 120, hfov_deg: 79, min_depth_m: 0.5, "
         "max_depth_m: 5.0, height_m: 0.88}\nrgb_encoding: jpeg\nrgb_delivery: " +
         rgb_delivery + "\njpeg_quality: 80\ncache_dir: " + cache_dir + "\nrepublish_s: 0.5\n";
}

// A config dir for a sim process under test: small_sim_config and the shipped perception.yaml.
inline void write_small_sim_config(const TempDir& dir, const std::string& rgb_delivery) {
  write_text(dir.file("sim_bridge.yaml"), small_sim_config(rgb_delivery, dir.str()));
  auto perception = read_file(std::string(FSNAV_SOURCE_DIR) + "/config/perception.yaml");
  if (!perception) throw std::runtime_error(perception.error());
  write_file(dir.file("perception.yaml"), *perception);
}

inline void write_grey_png(const std::string& path, int width, int height, uint8_t value) {
  Image image = make_image(width, height, 1);
  std::fill(image.pixels.begin(), image.pixels.end(), value);
  write_file(path, encode_png(image));
}

}  // namespace fsnav::sim_bridge::testing
