#include "fsnav/memory_store/memory_config.hpp"

#include <set>

namespace fsnav::memory_store {

namespace {

// Category names are lower_snake_case, unique and fit the IDL's string<31>.
std::vector<std::string> category_list(const Config& c, const std::string& key) {
  auto names = c.get_string_list(key);
  if (names.empty()) throw ConfigError(c.source() + ": key '" + c.prefix() + "." + key + "' must not be empty");
  std::set<std::string> seen;
  for (const auto& name : names) {
    const bool well_formed = !name.empty() && name.size() <= 31 &&
                             name.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") == std::string::npos;
    if (!well_formed || !seen.insert(name).second) {
      throw ConfigError(c.source() + ": key '" + c.prefix() + "." + key + "' entry '" + name +
                        "': allowed are unique lower_snake_case names of at most 31 characters");
    }
  }
  return names;
}

GridSettings grid_settings(const Config& c) {
  c.expect_only({"coarsening", "max_occupancy_cells", "max_footprint_cells", "keyframe_ring", "instances_per_cell",
                 "supports_per_instance", "confirm_sightings", "instance_merge_radius_m"});
  GridSettings g;
  g.coarsening = c.get_int32("coarsening", 1, 8);  // a cell's observed mask has 64 bits
  g.max_occupancy_cells = c.get_int32("max_occupancy_cells", 8, 1 << 16);
  g.max_footprint_cells = c.get_int32("max_footprint_cells", 1, 1 << 20);
  g.keyframe_ring = c.get_int32("keyframe_ring", 1, 64);
  g.instances_per_cell = c.get_int32("instances_per_cell", 1, 64);
  g.supports_per_instance = c.get_int32("supports_per_instance", 1, 32);
  g.confirm_sightings = c.get_int32("confirm_sightings", 1, 100);
  g.instance_merge_radius_m = c.get_double("instance_merge_radius_m", 0.01, 5.0);
  return g;
}

KeyframeSettings keyframe_settings(const Config& c) {
  c.expect_only({"max_floors", "per_floor_capacity", "max_jpeg_bytes", "max_width", "max_height"});
  KeyframeSettings k;
  k.max_floors = c.get_int32("max_floors", 1, 8);  // MemoryReply.floors holds 8
  k.per_floor_capacity = c.get_int32("per_floor_capacity", 1, 100000);
  k.max_jpeg_bytes = c.get_int32("max_jpeg_bytes", 256, 1 << 22);
  k.max_width = c.get_int32("max_width", 8, 4096);
  k.max_height = c.get_int32("max_height", 8, 4096);
  return k;
}

RetrievalSettings retrieval_settings(const Config& c) {
  c.expect_only({"lambda_per_m", "min_distance_m", "max_distance_m", "relaxed_radius_cells", "instance_radius_m",
                 "coverage_radius_m", "room_radius_m", "default_keyframes", "context_lines", "wait_for_writes_s",
                 "occlusion_check", "occlusion_tolerance_m", "target_height_m"});
  RetrievalSettings r;
  r.lambda_per_m = c.get_double("lambda_per_m", 0.0, 10.0);
  r.min_distance_m = c.get_double("min_distance_m", 0.0, 50.0);
  r.max_distance_m = c.get_double("max_distance_m", 0.1, 100.0);
  if (r.max_distance_m <= r.min_distance_m) {
    throw ConfigError(c.source() + ": key '" + c.prefix() + ".max_distance_m' = " + std::to_string(r.max_distance_m) +
                      ": must be greater than min_distance_m");
  }
  r.relaxed_radius_cells = c.get_int32("relaxed_radius_cells", 1, 16);
  r.instance_radius_m = c.get_double("instance_radius_m", 0.1, 50.0);
  r.coverage_radius_m = c.get_double("coverage_radius_m", 0.1, 50.0);
  r.room_radius_m = c.get_double("room_radius_m", 0.0, 50.0);
  r.default_keyframes = c.get_int32("default_keyframes", 1, 32);  // MemoryReply.keyframes holds 32
  r.context_lines = c.get_int32("context_lines", 1, 64);
  r.wait_for_writes_s = c.get_double("wait_for_writes_s", 0.0, 10.0);
  r.occlusion_check = c.get_bool("occlusion_check");
  r.occlusion_tolerance_m = c.get_double("occlusion_tolerance_m", 0.0, 2.0);
  r.target_height_m = c.get_double("target_height_m", 0.0, 3.0);
  return r;
}

Map3dSettings map3d_settings(const Config& c) {
  c.expect_only({"resolution_m", "max_range_m", "max_depth_m", "max_depth_width", "max_depth_height",
                  "min_stair_opening_m2"});
  Map3dSettings m;
  m.resolution_m = c.get_double("resolution_m", 0.01, 1.0);
  m.max_range_m = c.get_double("max_range_m", 0.5, 50.0);
  m.max_depth_m = c.get_double("max_depth_m", 0.5, 65.0);  // depth travels as uint16 millimetres
  m.max_depth_width = c.get_int32("max_depth_width", 1, 4800);
  m.max_depth_height = c.get_int32("max_depth_height", 1, 4800);
  m.min_stair_opening_m2 = c.get_double("min_stair_opening_m2", 0.0, 100.0);
  constexpr long kIdlDepthValues = 4800;  // idl KeyframeDepth.depth_mm
  if (static_cast<long>(m.max_depth_width) * m.max_depth_height > kIdlDepthValues) {
    throw ConfigError(c.source() + ": keys '" + c.prefix() + ".max_depth_width' x 'max_depth_height' = " +
                      std::to_string(m.max_depth_width) + "x" + std::to_string(m.max_depth_height) +
                      ": at most 4800 values (the IDL's bound)");
  }
  return m;
}

MontageSettings montage_settings(const Config& c) {
  c.expect_only({"max_tiles", "tile_width", "tile_height", "jpeg_quality"});
  MontageSettings m;
  m.max_tiles = c.get_int32("max_tiles", 1, 32);
  m.tile_width = c.get_int32("tile_width", 16, 1024);
  m.tile_height = c.get_int32("tile_height", 16, 1024);
  m.jpeg_quality = c.get_int32("jpeg_quality", 10, 100);
  return m;
}

}  // namespace

MemoryConfig load_memory_config(const Config& config) {
  config.expect_only({"grid", "keyframes", "retrieval", "map3d", "montage", "episode_log", "categories"});
  MemoryConfig out;
  out.grid = grid_settings(config.section("grid"));
  out.keyframes = keyframe_settings(config.section("keyframes"));
  out.retrieval = retrieval_settings(config.section("retrieval"));
  out.map3d = map3d_settings(config.section("map3d"));
  out.montage = montage_settings(config.section("montage"));
  out.episode_log = episode_log::load_episode_log_config(config.section("episode_log"));
  const Config categories = config.section("categories");
  categories.expect_only({"objects", "rooms"});
  out.object_categories = category_list(categories, "objects");
  out.room_types = category_list(categories, "rooms");
  return out;
}

}  // namespace fsnav::memory_store
