// FloorMaps: the per-floor maps, the floor the robot is on, passages and collision marks.
#include "fsnav/reactive_base/floor_maps.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "fsnav/common/geometry.hpp"

namespace fsnav::reactive_base {
namespace {

// A blocked forward move that leaves the robot within this of where it was is a standstill.
constexpr double kStandstillM = 0.01;

}  // namespace

const FloorState* FloorMaps::floor(int index) const {
  auto it = floors_.find(index);
  return it == floors_.end() ? nullptr : it->second.get();
}

FloorState* FloorMaps::floor(int index) {
  auto it = floors_.find(index);
  return it == floors_.end() ? nullptr : it->second.get();
}

bool FloorMaps::update_floor(ActionKind last_action) {
  const Pose3& pose = robot_.pose;
  // The floor is the plane of the pose's z (FloorPlanes), never the simulator's index.
  const int plane = planes_.update(pose, last_action == ActionKind::MoveForward);
  if (!floors_.empty() && plane == floor_index_) {
    if (planes_.level()) last_level_position_ = robot_.position();
    return false;
  }
  const int left = floor_index_;
  const bool first = floors_.empty();
  floor_index_ = plane;
  if (!floors_.count(floor_index_)) {
    floors_[floor_index_] = make_floor(floor_index_, pose.x, pose.y, config_);
    spdlog::info("floor {}: new maps at ({:.2f}, {:.2f}, z {:.2f})", floor_index_, pose.x, pose.y, pose.z);
  } else {
    here().scan_remaining = config_.behaviour.scan_turns;
    here().steps_here = 0;
    here().stalls_here = 0;
    spdlog::info("floor {}: back on a known floor", floor_index_);
  }
  if (!first) record_passages(left, floor_index_);
  last_level_position_ = robot_.position();
  return true;
}

void FloorMaps::record_passages(int from_floor, int to_floor) {
  const Eigen::Vector2d d = robot_.position() - last_level_position_;
  if (d.norm() < 1e-6) return;  // carried, not walked: no stair to name
  const double heading = std::atan2(d.y(), d.x());
  const auto add = [&](FloorState& f, const Eigen::Vector2d& at, int to, double onto) {
    const bool known = std::any_of(f.passages.begin(), f.passages.end(), [&](const StairLandmark& p) {
      return p.to_floor == to && (p.position - at).norm() <= config_.stairs.merge_radius_m;
    });
    if (!known) f.passages.push_back(StairLandmark{at, to > f.index, false, to, onto, std::nullopt});
  };
  add(*floors_.at(from_floor), last_level_position_, to_floor, heading);
  add(here(), robot_.position(), from_floor, wrap_angle(heading + M_PI));
  spdlog::info("step {}: floor {} -> {} by the stair from ({:.2f}, {:.2f}) to ({:.2f}, {:.2f})", robot_.step,
               from_floor, to_floor, last_level_position_.x(), last_level_position_.y(), robot_.pose.x, robot_.pose.y);
}

bool FloorMaps::on_floor_plane() const {
  return std::abs(planes_.height_above_plane(robot_.pose.z)) <= config_.map.obstacle_min_height_m;
}

std::vector<VisibleCell> FloorMaps::map_view(const StepInput& input, bool shows_goal_candidate) {
  FloorState& f = here();
  scan_depth(input.camera, input.depth_mm, robot_.pose, config_.map, view_);
  std::vector<VisibleCell> visible = visible_cells(view_, f.occupancy.transform(), f.occupancy.rows(), f.occupancy.cols());
  f.occupancy.integrate(view_, visible);
  const float score = input.image_text_score;
  if (std::isfinite(score)) {
    f.values.integrate(visible, input.camera.hfov_rad, std::clamp(score, 0.0f, 1.0f));
  }
  // A frame the room classifier has no word on (no room in view, no classifier) says nothing.
  for (const RoomProbability& room : input.room_probabilities) {
    if (room.room_type != config_.frontiers.stair_search_room || !std::isfinite(room.probability)) continue;
    f.stair_rooms.integrate(visible, input.camera.hfov_rad, std::clamp(room.probability, 0.0f, 1.0f));
  }
  if (config_.frontiers.searched_views > 0 && !shows_goal_candidate) {
    f.searched.integrate(visible, config_.objects.evidence_range_m);
  }
  return visible;
}

bool FloorMaps::map_collision(const StepInput& input, double attempted_yaw, const Eigen::Vector2d& from,
                              ActionKind last_action, bool climbing) {
  const bool collided = last_collisions_ && input.collisions > *last_collisions_;
  last_collisions_ = input.collisions;
  // On a ramp the robot collides with what it climbs.
  last_forward_blocked_ = collided && last_action == ActionKind::MoveForward;
  if (!config_.map.mark_collisions || !last_forward_blocked_ || climbing) {
    blocked_in_place_ = 0;
    return false;
  }
  blocked_in_place_ = (robot_.position() - from).norm() < kStandstillM ? blocked_in_place_ + 1 : 0;
  if (!mark_blocked_heading(attempted_yaw)) return false;
  ++mapped_collisions_;
  return true;
}

bool FloorMaps::mark_blocked_heading(double attempted_yaw) {
  // Whatever stopped the centre is within one radius of where it was heading. A short segment
  // across the heading, one radius and one cell ahead, closes that heading to the planner (whose
  // inflation is only a cost); narrower than a door's clearance, so a door stays open. Blocked
  // again where it stands, the robot hit something beside that segment: the segment widens
  // with each such collision, up to the robot's diameter. A path that skirts a narrow mark
  // bends less than the turn threshold, so the robot drove into the same spot for hundreds
  // of steps (gibson-train Forkland:13 under full: 280 steps, one position).
  OccupancyMap& map = here().occupancy;
  const double res = map.transform().resolution;
  const int repeats = std::max(0, blocked_in_place_ - 1);
  const double half_width =
      std::min(config_.map.collision_mark_half_width_m * (1 + repeats), config_.map.agent_radius_m + res);
  const Eigen::Vector2d ahead(std::cos(attempted_yaw), std::sin(attempted_yaw)), across(-ahead.y(), ahead.x());
  const Eigen::Vector2d centre = robot_.position() + (config_.map.agent_radius_m + res) * ahead;
  bool marked = false;
  for (double lateral = -half_width; lateral <= half_width + 1e-9; lateral += res / 2) {
    const Eigen::Vector2d p = centre + lateral * across;
    const Cell c = map.transform().world_to_cell(p.x(), p.y());
    if (!map.contains(c) || map.state(c) == CellState::Obstacle) continue;
    map.mark_obstacle(c);
    marked = true;
  }
  return marked;
}

void FloorMaps::mark_footprint() {
  here().occupancy.mark_footprint(robot_.pose.x, robot_.pose.y, config_.map.agent_radius_m);
}

void FloorMaps::update_frontiers(uint32_t keyframe_id, const TargetSuppression& suppression) {
  FloorState& f = here();
  f.frontiers = extract_frontiers(f.occupancy, config_.frontiers.min_size_cells);
  // Before the floor counts as explored, slivers in the inflation band count too (a doorway
  // seen at a grazing angle): without them the base stopped right after its opening scan in
  // rooms whose exit it had seen only that way (gibson-train: 10 of 400 reactive_only episodes).
  if (f.frontiers.empty())
    f.frontiers = extract_frontiers(f.occupancy, config_.frontiers.min_size_cells, FrontierCells::IncludingInflation);
  f.tracker.track(f.frontiers, keyframe_id);
  for (Frontier& fr : f.frontiers) {
    const double x = fr.waypoint.x(), y = fr.waypoint.y(), radius = config_.frontiers.value_radius_m;
    fr.value = f.values.mean_around(x, y, radius) *
               (1.0 - searched_fraction(f.searched, f.values, x, y, radius, config_.frontiers.searched_views));
  }
  measure_frontier_distances(f);
  const bool stair_search = in_stair_search(f);
  for (Frontier& fr : f.frontiers) {
    fr.stair_room = stair_search ? f.stair_rooms.mean_around(fr.waypoint.x(), fr.waypoint.y(), config_.frontiers.value_radius_m) : 0.0;
  }
  std::erase_if(f.frontiers,
                [&](const Frontier& fr) { return suppression.suppressed(fr.waypoint, floor_index_, robot_.step); });
  ++f.steps_here;
  f.explored_history.push_back(f.occupancy.explored_m2());
  if (static_cast<int>(f.explored_history.size()) > config_.triggers.floor_stall_window) {
    f.explored_history.pop_front();
  }
  if (!f.frontiers.empty()) f.exhausted = false;
}

void FloorMaps::measure_frontier_distances(FloorState& f) {
  for (Frontier& fr : f.frontiers) fr.distance_m = (fr.waypoint - robot_.position()).norm();
  if (!config_.frontiers.walk_distance || f.frontiers.empty()) return;
  const OccupancyMap& map = f.occupancy;
  // The planner's window: the explored area and a margin, where its paths run.
  const CellBounds window = map.explored_bounds().grown(
      static_cast<int>(config_.planner.search_margin_m / map.transform().resolution), map.rows(), map.cols());
  const int block = std::max(1, static_cast<int>(std::lround(config_.frontiers.walk_block_m / map.transform().resolution)));
  std::vector<Cell> waypoints;
  for (const Frontier& fr : f.frontiers) waypoints.push_back(fr.waypoint_cell);
  travel_.compute(map, map.transform().world_to_cell(robot_.pose.x, robot_.pose.y), window,
                  1.0 + config_.planner.unknown_cost, block, waypoints);
  for (Frontier& fr : f.frontiers) {
    if (const auto walk = travel_.metres_to(fr.waypoint_cell)) fr.distance_m = *walk;
  }
}

std::vector<FloorSummary> FloorMaps::floor_summaries() const {
  std::map<int, FloorSummary> known;
  for (const auto& [index, f] : floors_) {
    known[index] = FloorSummary{index, static_cast<float>(f->occupancy.explored_m2()),
                                static_cast<uint32_t>(f->frontiers.size()), f->exhausted};
  }
  for (const auto& [index, f] : floors_) {
    for (const StairLandmark& s : f->stairs()) {
      if (!known.count(s.to_floor)) known[s.to_floor] = FloorSummary{s.to_floor, 0, 0, false, false};
    }
  }
  // The entry to each other floor from here: the nearest known stair on this floor that leads there.
  const Pose3& pose = robot_.pose;
  for (const StairLandmark& s : here().stairs()) {
    FloorSummary& there = known[s.to_floor];
    const double d = (s.position - robot_.position()).norm();
    if (!there.has_entry || d < std::hypot(there.entry_x - pose.x, there.entry_y - pose.y)) {
      there.has_entry = true;
      there.entry_x = s.position.x();
      there.entry_y = s.position.y();
      there.entry_leads_up = s.to_floor > floor_index_;
    }
  }
  std::vector<FloorSummary> out;
  for (const auto& [index, summary] : known) out.push_back(summary);
  return out;
}

std::vector<FrontierSummary> FloorMaps::frontier_summaries() const {
  std::vector<FrontierSummary> out;
  for (const Frontier& f : here().frontiers) {
    out.push_back(FrontierSummary{f.id, f.waypoint.x(), f.waypoint.y(), static_cast<float>(f.value),
                                  static_cast<float>(f.distance_m), f.discovery_keyframe_id});
  }
  return out;
}

// A floor that showed no cue of the goal over a floor-stall window, with no floor known beyond
// the ones walked: the goal may well be elsewhere, and the way there is a stair not seen yet.
// Stairs open onto halls and corridors, not into bedrooms: the frontiers those views showed
// come first. The window first: the goal is most often near, and the rooms nearest the start
// are searched as before (starting at once cost same-floor episodes, docs/evaluation.md,
// session 21).
bool FloorMaps::in_stair_search(const FloorState& f) const {
  const FrontierConfig& frontiers = config_.frontiers;
  if (frontiers.stair_search_nearer_m <= 0 || frontiers.cue_min_value <= 0) return false;
  // Time on the floor, not the stall test's window, which a stall starts afresh: the search
  // goes on past a stall the robot stays for.
  if (f.steps_here < config_.triggers.floor_stall_window) return false;
  // Cues that had that many windows to pay no longer hold the search off: on a large floor
  // without the goal, decoy rooms kept showing cues, and the stair was never seen.
  const int past_cues = frontiers.stair_search_past_cues_windows;
  const bool cues_outlived = past_cues > 0 && f.steps_here >= past_cues * config_.triggers.floor_stall_window;
  const bool held_off_by_a_cue =
      !cues_outlived && std::any_of(f.frontiers.begin(), f.frontiers.end(),
                                    [&](const Frontier& fr) { return fr.value >= frontiers.cue_min_value; });
  // Last: the known floors come from every floor's stair landmarks (fitted axes included).
  return !held_off_by_a_cue && !unvisited_floor_known();
}

bool FloorMaps::unvisited_among(const std::set<int>& known) const {
  return std::any_of(known.begin(), known.end(), [&](int index) { return !floor(index); });
}

std::set<int> FloorMaps::known_floors() const {
  std::set<int> known;
  for (const auto& [index, f] : floors_) {
    known.insert(index);
    for (const StairLandmark& s : f->stairs()) known.insert(s.to_floor);
  }
  return known;
}

}  // namespace fsnav::reactive_base
