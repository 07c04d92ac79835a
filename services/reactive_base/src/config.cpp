#include "fsnav/reactive_base/config.hpp"

namespace fsnav::reactive_base {
namespace {

MapConfig load_map(const Config& c) {
  c.expect_only({"resolution_m", "size_m", "depth_stride", "obstacle_min_height_m", "obstacle_max_height_m",
                 "agent_radius_m", "inflation_margin_m", "mark_collisions", "collision_mark_half_width_m"});
  MapConfig m;
  m.resolution_m = c.get_double("resolution_m", 0.01, 0.5);
  m.size_m = c.get_double("size_m", 5, 400);
  m.depth_stride = c.get_int32("depth_stride", 1, 32);
  m.obstacle_min_height_m = c.get_double("obstacle_min_height_m", 0.01, 1.0);
  m.obstacle_max_height_m = c.get_double("obstacle_max_height_m", m.obstacle_min_height_m + 0.01, 5.0);
  m.agent_radius_m = c.get_double("agent_radius_m", 0.0, 1.0);
  m.inflation_margin_m = c.get_double("inflation_margin_m", 0.0, 0.5);
  m.mark_collisions = c.get_bool("mark_collisions");
  m.collision_mark_half_width_m = c.get_double("collision_mark_half_width_m", 0.0, 1.0);
  return m;
}

ObjectConfig load_objects(const Config& c) {
  c.expect_only({"cluster_tolerance_m", "min_support", "min_detection_ratio", "evidence_range_m", "depth_band_m", "min_point_height_m", "mask_erosion_px",
                 "mask_cluster_m", "min_score"});
  ObjectConfig o;
  o.cluster_tolerance_m = c.get_double("cluster_tolerance_m", 0.05, 5.0);
  o.min_support = c.get_int32("min_support", 1, 100);
  o.min_detection_ratio = c.get_double("min_detection_ratio", 0.0, 1.0);
  o.evidence_range_m = c.get_double("evidence_range_m", 0.1, 20.0);
  o.depth_band_m = c.get_double("depth_band_m", 0.05, 5.0);
  o.min_point_height_m = c.get_double("min_point_height_m", 0.0, 1.0);
  o.mask_erosion_px = c.get_int32("mask_erosion_px", 0, 50);
  o.mask_cluster_m = c.get_double("mask_cluster_m", 0.01, 2.0);
  o.min_score = c.get_double("min_score", 0.0, 1.0);
  return o;
}

FrontierConfig load_frontiers(const Config& c) {
  c.expect_only({"min_size_cells", "value_radius_m", "switch_margin", "distance_weight_per_m", "cue_min_value",
                 "walk_distance", "walk_block_m", "match_radius_m", "reached_radius_m", "stair_search_room",
                 "stair_search_nearer_m", "stair_search_past_cues_windows", "searched_views"});
  FrontierConfig f;
  f.min_size_cells = c.get_int32("min_size_cells", 1, 10000);
  f.value_radius_m = c.get_double("value_radius_m", 0.0, 5.0);
  f.switch_margin = c.get_double("switch_margin", 0.0, 1.0);
  f.distance_weight_per_m = c.get_double("distance_weight_per_m", 0.0, 1.0);
  f.cue_min_value = c.get_double("cue_min_value", 0.0, 1.0);
  f.walk_distance = c.get_bool("walk_distance");
  f.walk_block_m = c.get_double("walk_block_m", 0.01, 1.0);
  f.match_radius_m = c.get_double("match_radius_m", 0.05, 10.0);
  f.reached_radius_m = c.get_double("reached_radius_m", 0.05, 5.0);
  f.stair_search_room = c.get_string("stair_search_room");
  if (f.stair_search_room.empty()) {
    throw ConfigError(c.source() + ": key '" + c.prefix() + ".stair_search_room' = \"\": a room type the room classifier names (hallway)");
  }
  f.stair_search_nearer_m = c.get_double("stair_search_nearer_m", 0.0, 100.0);
  f.stair_search_past_cues_windows = c.get_int32("stair_search_past_cues_windows", 0, 100);
  f.searched_views = c.get_int32("searched_views", 0, 255);  // the count saturates at 255
  return f;
}

PlannerConfig load_planner(const Config& c) {
  c.expect_only({"inflated_cost", "unknown_cost", "replan_interval", "lookahead_m", "lookahead_max_m",
                 "turn_threshold_rad", "search_margin_m"});
  PlannerConfig p;
  p.inflated_cost = c.get_double("inflated_cost", 0.0, 1000.0);
  p.unknown_cost = c.get_double("unknown_cost", 0.0, 1000.0);
  p.replan_interval = c.get_int32("replan_interval", 1, 100);
  p.lookahead_m = c.get_double("lookahead_m", 0.05, 5.0);
  p.lookahead_max_m = c.get_double("lookahead_max_m", p.lookahead_m, 10.0);
  p.turn_threshold_rad = c.get_double("turn_threshold_rad", 0.01, 3.14);
  p.search_margin_m = c.get_double("search_margin_m", 0.0, 50.0);
  return p;
}

BehaviourConfig load_behaviour(const Config& c) {
  c.expect_only({"scan_turns", "success_distance_m", "stop_distance_m", "turn_rad", "forward_m",
                 "recovery_forward_steps", "suppress_steps", "suppress_radius_m", "escalation_window"});
  BehaviourConfig b;
  b.scan_turns = c.get_int32("scan_turns", 0, 64);
  b.success_distance_m = c.get_double("success_distance_m", 0.1, 10.0);
  b.stop_distance_m = c.get_double("stop_distance_m", 0.1, b.success_distance_m);
  b.turn_rad = c.get_double("turn_rad", 0.01, 3.14);
  b.forward_m = c.get_double("forward_m", 0.01, 2.0);
  b.recovery_forward_steps = c.get_int32("recovery_forward_steps", 0, 20);
  b.suppress_steps = c.get_int32("suppress_steps", 0, 10000);
  b.suppress_radius_m = c.get_double("suppress_radius_m", 0.0, 20.0);
  b.escalation_window = c.get_int32("escalation_window", 1, 10000);
  return b;
}

TriggerConfig load_triggers(const Config& c) {
  c.expect_only({"contact_window", "contact_threshold", "contact_cooldown", "displacement_window",
                 "displacement_min_m", "far_distance_m", "min_retrigger_steps", "floor_stall_window",
                 "floor_stall_min_gain_m2", "floor_stall_value_below", "rescans_per_floor"});
  TriggerConfig t;
  t.contact_window = c.get_int32("contact_window", 1, 1000);
  t.contact_threshold = c.get_int32("contact_threshold", 1, t.contact_window);
  t.contact_cooldown = c.get_int32("contact_cooldown", 0, 10000);
  t.displacement_window = c.get_int32("displacement_window", 2, 10000);
  t.displacement_min_m = c.get_double("displacement_min_m", 0.0, 100.0);
  t.far_distance_m = c.get_double("far_distance_m", 0.0, 1000.0);
  t.min_retrigger_steps = c.get_int32("min_retrigger_steps", 0, 10000);
  t.floor_stall_window = c.get_int32("floor_stall_window", 1, 10000);
  t.floor_stall_min_gain_m2 = c.get_double("floor_stall_min_gain_m2", 0.0, 10000.0);
  t.floor_stall_value_below = c.get_double("floor_stall_value_below", 0.0, 10.0);
  t.rescans_per_floor = c.get_int32("rescans_per_floor", 0, 100);
  return t;
}

FloorConfig load_floors(const Config& c) {
  c.expect_only({"gap_m", "storey_height_m", "level_slope"});
  FloorConfig f;
  f.storey_height_m = c.get_double("storey_height_m", 1.0, 20.0);
  // Below half a storey a new plane could open before the robot is level on the next floor;
  // at a storey or more two floors would merge.
  f.gap_m = c.get_double("gap_m", 0.5 * f.storey_height_m, 0.99 * f.storey_height_m);
  f.level_slope = c.get_double("level_slope", 0.01, 1.0);
  return f;
}

StairConfig load_stairs(const Config& c) {
  c.expect_only({"categories", "direction_min_height_m", "approach_radius_m", "foot_clearance_m", "axis_min_points", "axis_max_residual_m",
                 "axis_min_rise_m", "axis_max_edge_gap_m", "climb_max_steps", "felt_min_travel_m", "approach_max_steps",
                 "merge_radius_m"});
  StairConfig s;
  s.categories = c.get_string_list("categories");
  s.direction_min_height_m = c.get_double("direction_min_height_m", 0.05, 2.0);
  s.approach_radius_m = c.get_double("approach_radius_m", 0.1, 5.0);
  s.foot_clearance_m = c.get_double("foot_clearance_m", 0.0, 3.0);
  s.axis.min_points = c.get_int32("axis_min_points", 3, 100000);
  s.axis.max_residual_m = c.get_double("axis_max_residual_m", 0.01, 2.0);
  s.axis.min_rise_m = c.get_double("axis_min_rise_m", 0.0, 5.0);
  s.axis.max_edge_gap_m = c.get_double("axis_max_edge_gap_m", 0.0, 5.0);
  s.climb_max_steps = c.get_int32("climb_max_steps", 1, 1000);
  s.felt_min_travel_m = c.get_double("felt_min_travel_m", 0.0005, 0.1);
  s.approach_max_steps = c.get_int32("approach_max_steps", 1, 10000);
  s.merge_radius_m = c.get_double("merge_radius_m", 0.05, 10.0);
  return s;
}

GateConfig load_gate(const Config& c) {
  c.expect_only({"max_requests_per_step", "crop_margin_px", "same_instance_radius_m", "reask_closer_m",
                 "reask_bearing_rad", "reask_extent_ratio", "second_look_below", "second_look_min_score", "second_look_within_m",
                 "second_look_closer_m", "second_look_view_m", "second_look_max_steps"});
  GateConfig g;
  g.max_requests_per_step = c.get_int32("max_requests_per_step", 0, 64);
  g.crop_margin_px = c.get_int32("crop_margin_px", 0, 200);
  g.same_instance_radius_m = c.get_double("same_instance_radius_m", 0.05, 5.0);
  g.reask_closer_m = c.get_double("reask_closer_m", 0.1, 20.0);
  g.reask_bearing_rad = c.get_double("reask_bearing_rad", 0.05, 3.1416);
  g.reask_extent_ratio = c.get_double("reask_extent_ratio", 1.1, 100.0);
  g.second_look_below = c.get_double("second_look_below", 0.0, 1.0);
  g.second_look_min_score = c.get_double("second_look_min_score", 0.0, 1.0);
  g.second_look_within_m = c.get_double("second_look_within_m", 0.5, 50.0);
  g.second_look_closer_m = c.get_double("second_look_closer_m", 0.05, 20.0);
  g.second_look_view_m = c.get_double("second_look_view_m", 0.2, 10.0);
  g.second_look_max_steps = c.get_int32("second_look_max_steps", 1, 10000);
  return g;
}

MemoryWriterConfig load_memory(const Config& c) {
  c.expect_only({"keyframe_translation_m", "keyframe_rotation_rad", "thumbnail_width", "thumbnail_height",
                 "semantic_block", "depth_stride"});
  MemoryWriterConfig m;
  m.keyframe_translation_m = c.get_double("keyframe_translation_m", 0.01, 100.0);
  m.keyframe_rotation_rad = c.get_double("keyframe_rotation_rad", 0.01, 6.3);
  m.thumbnail_width = c.get_int32("thumbnail_width", 8, 1024);
  m.thumbnail_height = c.get_int32("thumbnail_height", 8, 1024);
  m.semantic_block = c.get_int32("semantic_block", 1, 64);
  m.depth_stride = c.get_int32("depth_stride", 1, 64);
  return m;
}

ServiceConfig load_service(const Config& c) {
  c.expect_only(
      {"gate_timeout_ms", "command_timeout_ms", "gate_timeout_fast_ms", "command_timeout_fast_ms", "frame_timeout_ms"});
  ServiceConfig s;
  s.gate_timeout_ms = c.get_int32("gate_timeout_ms", 1, 600000);
  s.command_timeout_ms = c.get_int32("command_timeout_ms", 1, 600000);
  s.gate_timeout_fast_ms = c.get_int32("gate_timeout_fast_ms", s.gate_timeout_ms, 600000);
  s.command_timeout_fast_ms = c.get_int32("command_timeout_fast_ms", s.command_timeout_ms, 600000);
  s.frame_timeout_ms = c.get_int32("frame_timeout_ms", 1, 600000);
  return s;
}


}  // namespace

ReactiveConfig load_reactive_config(const Config& config) {
  config.expect_only({"map", "objects", "frontiers", "planner", "behaviour", "triggers", "floors", "stairs", "gate",
                       "memory", "service", "episode_log"});
  ReactiveConfig r;
  r.map = load_map(config.section("map"));
  r.objects = load_objects(config.section("objects"));
  r.frontiers = load_frontiers(config.section("frontiers"));
  r.planner = load_planner(config.section("planner"));
  r.behaviour = load_behaviour(config.section("behaviour"));
  r.triggers = load_triggers(config.section("triggers"));
  r.floors = load_floors(config.section("floors"));
  r.stairs = load_stairs(config.section("stairs"));
  r.gate = load_gate(config.section("gate"));
  r.memory = load_memory(config.section("memory"));
  r.service = load_service(config.section("service"));
  r.episode_log = episode_log::load_episode_log_config(config.section("episode_log"));
  return r;
}

}  // namespace fsnav::reactive_base
