#pragma once
// Settings of the coordinate-anchored memory (config/memory_store.yaml). Every capacity
// that bounds memory use lives here; docs/memory.md states the resulting bound.
#include <string>
#include <vector>

#include "fsnav/common/config.hpp"
#include "fsnav/episode_log/log_dir.hpp"

namespace fsnav::memory_store {

struct GridSettings {
  int coarsening = 8;                 // semantic cell = coarsening² occupancy cells (0.4 m at 5 cm)
  int max_occupancy_cells = 4096;     // footprint indices must lie in [0, this) on both axes
  int max_footprint_cells = 40000;    // per observation
  int keyframe_ring = 8;              // keyframe ids kept per semantic cell
  int instances_per_cell = 8;
  int supports_per_instance = 6;      // supporting keyframe ids kept per instance
  int confirm_sightings = 2;          // an instance is retrievable from this many sightings
  double instance_merge_radius_m = 0.6;
};

struct KeyframeSettings {
  int max_floors = 8;  // floors 0 .. max_floors-1
  int per_floor_capacity = 500;
  int max_jpeg_bytes = 32768;
  int max_width = 320;
  int max_height = 240;
};

struct RetrievalSettings {
  double lambda_per_m = 0.1;       // λ of s(k) = cos(Δβ) − λ·d
  double min_distance_m = 0.5;     // distance band of a recalled view
  double max_distance_m = 5.0;
  int relaxed_radius_cells = 2;    // semantic cells searched around the query on the relaxed rung
  double instance_radius_m = 3.0;  // "nearby" confirmed instances
  double coverage_radius_m = 2.0;  // neighbourhood of the coverage statistic
  double room_radius_m = 1.2;      // neighbourhood voting for the room estimate when the cell has none
  int default_keyframes = 4;       // when MemoryQuery.max_items is 0
  int context_lines = 8;           // keyframes listed in a step context
  double wait_for_writes_s = 0.5;  // a query of step k waits at most this long for the writes of step k
  // Occlusion-aware recall (docs/memory.md "The 3-D map"): a keyframe is a candidate view of a
  // query point only when the ray from its camera to the point, `target_height_m` above the
  // keyframe's floor, crosses no occupied voxel before its last `occlusion_tolerance_m`.
  bool occlusion_check = true;
  double occlusion_tolerance_m = 0.3;
  double target_height_m = 0.5;
};

// The 3-D map built from keyframe depth (an OcTree) and the bounds of that depth.
struct Map3dSettings {
  double resolution_m = 0.2;   // voxel edge
  double max_range_m = 5.0;    // ray-cast insertion up to here (the depth sensor's range); beyond, free space only
  double max_depth_m = 10.0;   // a depth value above this is malformed (0 = no return)
  int max_depth_width = 80;    // a keyframe's depth image is at most this size (the IDL holds 4800 values)
  int max_depth_height = 60;
  double min_stair_opening_m2 = 0.2;  // a hole seen through a floor's plane counts as a stair opening from this size
};

struct MontageSettings {
  int max_tiles = 8;
  int tile_width = 160;
  int tile_height = 120;
  int jpeg_quality = 85;
};

struct MemoryConfig {
  GridSettings grid;
  KeyframeSettings keyframes;
  RetrievalSettings retrieval;
  Map3dSettings map3d;
  MontageSettings montage;
  episode_log::EpisodeLogConfig episode_log;  // where each episode's map3d.bt goes (map_archive.hpp)
  std::vector<std::string> object_categories;
  std::vector<std::string> room_types;
};

// Reads and validates every key; a wrong value throws ConfigError naming key, value, allowed.
MemoryConfig load_memory_config(const Config& config);

}  // namespace fsnav::memory_store
