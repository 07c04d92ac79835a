#pragma once
// Seeded procedural buildings in the `fsnav-building/1` format: per floor a corridor with
// rooms on both sides (doors to the corridor, some between rooms), 1–3 floors joined by
// stair ramps at the corridor ends, room types, furniture and small objects placed by the
// room–object co-occurrence table, and clutter.
#include <cstdint>
#include <string>

#include "fsnav/building/building.hpp"

namespace fsnav::sim_bridge {

struct GeneratorParams {
  std::string name = "gen";
  uint64_t seed = 1;
  int floors = 1;                 // 1..3
  double width_m = 16, depth_m = 12;  // footprint
  double floor_height_m = 3.0;
  double agent_radius_m = 0.18;   // the navigable mask keeps this clear of walls and furniture
  int clutter_per_room_max = 2;
};

// Throws std::invalid_argument naming the parameter when it is out of range.
building::Building generate_building(const GeneratorParams& params);

}  // namespace fsnav::sim_bridge
