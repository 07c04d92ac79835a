#pragma once
// Small hand-made buildings for the sim tests.
#include <filesystem>
#include <fstream>
#include <string>

#include "fsnav/building/building.hpp"
#include "fsnav/common/image.hpp"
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

inline void write_grey_png(const std::string& path, int width, int height, uint8_t value) {
  Image image = make_image(width, height, 1);
  std::fill(image.pixels.begin(), image.pixels.end(), value);
  write_file(path, encode_png(image));
}

}  // namespace fsnav::sim_bridge::testing
