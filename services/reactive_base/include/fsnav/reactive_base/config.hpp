#pragma once
// Every threshold of the reactive base, read and validated from config/reactive_base.yaml.
#include <optional>
#include <string>
#include <vector>

#include "fsnav/common/config.hpp"
#include "fsnav/episode_log/log_dir.hpp"
#include "fsnav/reactive_base/stair_axis.hpp"

namespace fsnav::reactive_base {

struct MapConfig {
  double resolution_m = 0.05;
  double size_m = 60;              // each floor map is size × size, centred on the arrival pose
  int depth_stride = 4;            // mapping uses every n-th pixel in both directions
  double obstacle_min_height_m = 0.15;
  double obstacle_max_height_m = 1.6;
  double agent_radius_m = 0.18;
  // The planner's costly band reaches this much past the body: a forward move holds a heading
  // up to the follower's threshold off the path, so the body drifts sideways while it moves.
  double inflation_margin_m = 0.0;
  double inflation_radius_m() const { return agent_radius_m + inflation_margin_m; }
  // A forward move that collides marks the cell just ahead an obstacle: the depth misses what
  // is nearer than its minimum range (a door jamb passed closely), thin or transparent.
  bool mark_collisions = true;
  double collision_mark_half_width_m = 0.09;  // the marked segment, across the heading, each side
};

struct ObjectConfig {
  double cluster_tolerance_m = 0.4;
  int min_support = 2;             // fused detections before an instance is confirmed ...
  double min_detection_ratio = 0.25;  // ... and at least this share of its clear views detected ...
  double evidence_range_m = 3.0;      // ... counting the views within this range
  double depth_band_m = 0.4;       // box pixels within this of the median depth belong to the object ...
  double min_point_height_m = 0.1; // ... unless they are this close to the floor (floor inside the box)
  int mask_erosion_px = 5;         // a mask is eroded by this before it is back-projected ...
  double mask_cluster_m = 0.2;     // ... and only its largest cluster at this distance is the object
  double min_score = 0.3;
};

struct FrontierConfig {
  int min_size_cells = 8;
  double value_radius_m = 0.5;
  double switch_margin = 0.05;     // a new frontier must beat the current one by this utility
  double distance_weight_per_m = 0.0;  // utility = value - this x metres to the frontier
  double cue_min_value = 0.0;          // values below this count as this (no cue: rank by distance); 0: off
  bool walk_distance = false;          // distance = the walk over the map (TravelDistances), else the straight line
  double walk_block_m = 0.2;           // the walk is measured on blocks this wide
  double match_radius_m = 1.0;     // frontiers this close across steps keep their id
  double reached_radius_m = 0.5;
  // The stair search (docs/reactive_base.md, "Looking for stairs"): after a floor-stall window
  // on a floor with no cue and no floor known beyond it, a frontier counts as this many metres
  // nearer per unit of the probability that views of it showed `stair_search_room`. 0: off.
  std::string stair_search_room = "hallway";
  double stair_search_nearer_m = 0.0;
  // After this many floor-stall windows on a floor, a cue no longer holds the stair search off
  // (the floor's cues had that long to pay). 0: a cue always does.
  int stair_search_past_cues_windows = 0;
  // Searched rooms (docs/reactive_base.md): a cell seen free within objects.evidence_range_m in
  // this many frames without a goal candidate is searched, and a frontier's value is scaled by
  // the unsearched share of the seen cells around it. 0: off.
  int searched_views = 0;
};

struct PlannerConfig {
  double inflated_cost = 8;        // extra cost per inflated cell (agent radius band)
  double unknown_cost = 3;         // extra cost per unknown cell
  int replan_interval = 4;         // steps between replans toward the same target
  double lookahead_m = 0.5;         // the heading aims at least this far along the path
  double lookahead_max_m = 1.5;     // and as far as this where a straight line keeps as clear
  double turn_threshold_rad = 0.31;
  double search_margin_m = 2.0;    // the search window extends this far beyond the explored area
};

struct BehaviourConfig {
  int scan_turns = 12;
  double success_distance_m = 1.0;
  double stop_distance_m = 0.9;    // stop inside the success distance by this margin
  double turn_rad = 0.5235987755982988;
  double forward_m = 0.25;
  int recovery_forward_steps = 3;
  int suppress_steps = 60;         // tier-0 suppression of a stalled target
  double suppress_radius_m = 1.0;
  int escalation_window = 30;      // a second stall within this many steps escalates
};

struct TriggerConfig {
  int contact_window = 6;          // W
  int contact_threshold = 3;       // κ
  int contact_cooldown = 15;
  int displacement_window = 20;
  double displacement_min_m = 0.3;
  double far_distance_m = 3.0;     // d_far
  int min_retrigger_steps = 15;
  int floor_stall_window = 80;
  double floor_stall_min_gain_m2 = 9.0;
  double floor_stall_value_below = 0.0;  // > 0: a floor whose frontiers all score below this stalls too
  int rescans_per_floor = 2;
};

// Floors from the pose's z (floor_planes.hpp, docs/reactive_base.md "Floors").
struct FloorConfig {
  double gap_m = 1.5;            // z within this of a known floor plane: that floor; farther from all: a new one
  double storey_height_m = 3.0;  // a plane's label: lround(z / storey_height_m)
  double level_slope = 0.25;     // a forward move with |dz| <= this × its travel is on a floor, not a stair
};

struct StairConfig {
  std::vector<std::string> categories{"stairs"};
  double direction_min_height_m = 0.3;  // a seen stair's points this far above (below) the floor: it leads up (down)
  double approach_radius_m = 0.6;  // a stair seen without an axis: how near its points the climb starts
  double foot_clearance_m = 0.5;   // a stair up with an axis: its entry lies this far out from its foot
  StairAxisLimits axis;
  int climb_max_steps = 40;
  // A blocked climb move that slid at least this far tells the slope it slid along (stair_controller.hpp).
  double felt_min_travel_m = 0.005;
  int approach_max_steps = 120;
  double merge_radius_m = 1.0;
};

// The gate's verdict is kept per instance (gate_ledger.hpp); it is asked again only on new evidence.
struct GateConfig {
  int max_requests_per_step = 2;
  int crop_margin_px = 8;
  double same_instance_radius_m = 0.5;  // a detection this close to an asked instance's points is that instance
  double reask_closer_m = 1.0;          // new evidence: the robot is this much closer than when last asked ...
  double reask_bearing_rad = 0.785;     // ... or sees it from a direction this far from the last one ...
  double reask_extent_ratio = 2.0;      // ... or its box covers this many times more (or less) of it
  // A second look: a veto the model was less sure of than `second_look_below` is looked at once
  // more, from closer, when the detector scored it at least `second_look_min_score` (the two
  // disagree), while the robot is within `second_look_within_m` of the instance. The
  // look is asked from `second_look_closer_m` nearer than the veto, not nearer than
  // `second_look_view_m`, and given up after `second_look_max_steps`. 0 below: no second looks.
  double second_look_below = 0.8;
  double second_look_min_score = 0.6;
  double second_look_within_m = 5.0;
  double second_look_closer_m = 0.5;
  double second_look_view_m = 1.0;
  int second_look_max_steps = 30;
};

struct MemoryWriterConfig {
  double keyframe_translation_m = 0.75;
  double keyframe_rotation_rad = 0.785;
  int thumbnail_width = 160;
  int thumbnail_height = 120;
  int semantic_block = 8;          // Π = ⌊Π_px / 8⌋
  int depth_stride = 8;            // a keyframe's depth: every 8th pixel (80×60 of 640×480), widened to fit the IDL
};

// How long BaseNode waits for the slow layer within one step (wall-clock; slow_layer_waits.hpp).
struct ServiceConfig {
  int gate_timeout_ms = 500;
  int command_timeout_ms = 5000;
  // While the sim's clock says fast mode, model latency is modelled time and these waits only
  // guard against a hang: a real-time limit there makes a run depend on the machine's load.
  int gate_timeout_fast_ms = 10000;
  int command_timeout_fast_ms = 60000;
  // A step's image asked of the sim (rgb on request): it answers from the frame it holds.
  int frame_timeout_ms = 2000;
};

// Per-episode logs for fsnav-map (docs/map.md), written at episode end only; shared with
// memory_store, which puts each episode's 3-D map beside them.
using EpisodeLogConfig = episode_log::EpisodeLogConfig;
using episode_log::prepare_episode_log_dir;

struct ReactiveConfig {
  MapConfig map;
  ObjectConfig objects;
  FrontierConfig frontiers;
  PlannerConfig planner;
  BehaviourConfig behaviour;
  TriggerConfig triggers;
  FloorConfig floors;
  StairConfig stairs;
  GateConfig gate;
  MemoryWriterConfig memory;
  ServiceConfig service;
  EpisodeLogConfig episode_log;
};

// Reads every key (all are required, so the file documents every default); throws
// ConfigError naming file, key, value and what is allowed.
ReactiveConfig load_reactive_config(const Config& config);

}  // namespace fsnav::reactive_base
