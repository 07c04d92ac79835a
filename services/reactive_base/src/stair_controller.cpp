// StairController: the choice of stair and floor, and the stair FSM.
#include "fsnav/reactive_base/stair_controller.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "fsnav/common/geometry.hpp"
#include "fsnav/reactive_base/floor_stall.hpp"
#include "fsnav/reactive_base/planner.hpp"

namespace fsnav::reactive_base {

bool StairController::start(std::optional<int> wanted_floor) {
  const int here = maps_.index();
  const StairLandmark* best = nullptr;
  double best_distance = INFINITY;
  const auto landmarks = maps_.here().stairs();
  for (const StairLandmark& s : landmarks) {
    const int destination = s.to_floor;
    // A floor with no stair from here to it is reached by way of the floors between: a stair
    // toward it is taken when none leads there, the nearest of those that do when some do.
    const bool toward = wanted_floor && (destination - here) * (*wanted_floor - here) > 0;
    if (wanted_floor && !toward) continue;
    const double penalty = wanted_floor && destination != *wanted_floor ? 1e6 : 0.0;
    std::set<int> seen{here};
    if (!wanted_floor && !worth_visiting(destination, seen)) continue;
    const double d = (s.position - robot_.position()).norm() + penalty;
    if (!stair_failed(s.position) && d < best_distance) {
      best_distance = d;
      best = &s;
    }
  }
  if (!best) return false;
  // A stair with a heading (a passage, or a seen stair's axis) is approached to its level
  // point, close enough that the heading walks onto the stair.
  const double radius = best->heading ? config_.behaviour.forward_m : config_.stairs.approach_radius_m;
  run_ = StairRun{StairPhase::Approach, best->position, here, best->to_floor, 0, robot_.step, best->heading, radius,
                  best->seen_from};
  path_.reset();
  spdlog::info("step {}: stairs at ({:.2f}, {:.2f}) toward floor {}{}", robot_.step, best->position.x(),
               best->position.y(), best->to_floor,
               best->heading ? fmt::format(" (entered heading {:.2f} rad)", *best->heading) : std::string(" (by its points)"));
  return true;
}

bool StairController::worth_visiting(int index, std::set<int>& seen) const {
  const FloorState* there = maps_.floor(index);
  if (!there || !there->exhausted) return true;  // not visited, or something left there
  seen.insert(index);
  // An exhausted floor is worth passing through to one that is not.
  for (const StairLandmark& s : there->stairs()) {
    if (!seen.count(s.to_floor) && worth_visiting(s.to_floor, seen)) return true;
  }
  return false;
}

void StairController::fail() {
  spdlog::info("step {}: stairs at ({:.2f}, {:.2f}) did not change the floor", robot_.step, run_.stair.x(),
               run_.stair.y());
  failed_stairs_.push_back(FailedStair{run_.from_floor, run_.stair});
  // The steps of the run tell nothing of what staying on the floor yields: judged again over
  // a fresh window (else the failed run itself reads as a floor that gave up).
  maps_.here().explored_history.clear();
  run_ = StairRun{};
  path_.reset();
}

std::optional<ActionKind> StairController::act(Eigen::Vector2d& target) {
  target = run_.stair;
  if (run_.phase == StairPhase::Approach) {
    bool arrived = false;
    const auto a = approach(arrived);
    if (!arrived) return a;
  }
  if (robot_.step - run_.phase_start > config_.stairs.climb_max_steps) return std::nullopt;
  // Climbing: hold the heading onto the stairs; the map is not used (the ramp looks like an obstacle).
  follow_felt_slope();
  const ActionKind action = face(robot_.pose.yaw, run_.climb_heading, config_.planner.turn_threshold_rad);
  run_.move_from = action == ActionKind::MoveForward ? std::optional<Pose3>(robot_.pose) : std::nullopt;
  run_.move_step = robot_.step;
  return action;
}

void StairController::follow_felt_slope() {
  if (!run_.move_from || run_.move_step + 1 != robot_.step) return;
  const Pose3& from = *run_.move_from;
  const Eigen::Vector2d moved = robot_.position() - Eigen::Vector2d(from.x, from.y);
  const double travel = moved.norm();
  // A move that went through keeps the heading; one that stopped dead felt nothing.
  if (travel >= 0.5 * config_.behaviour.forward_m || travel < config_.stairs.felt_min_travel_m) return;
  // Level floor rises by at most `level_slope` per metre (floor_planes.hpp): a steeper slide
  // was along the ramp, whose railings guide a blocked robot along its axis. A climb aimed
  // from beside the stair's points at their centroid pushed into the railing for its 40 steps
  // (docs/reactive_base.md, "A blocked climb follows the slope it felt").
  const double rise = robot_.pose.z - from.z;
  if (std::abs(rise) <= config_.floors.level_slope * travel) return;
  const bool going_up = run_.to_floor > run_.from_floor;
  const double along = std::atan2(moved.y(), moved.x());
  const double heading = (rise > 0) == going_up ? along : wrap_angle(along + M_PI);
  spdlog::info("step {}: the climb slid along the slope: heading {:.2f} rad (was {:.2f})", robot_.step, heading,
               run_.climb_heading);
  run_.climb_heading = heading;
}

std::optional<ActionKind> StairController::approach(bool& arrived) {
  const OccupancyMap& map = maps_.here().occupancy;
  if (robot_.step - run_.phase_start > config_.stairs.approach_max_steps) return std::nullopt;
  // A stair down is seen as the stairwell's walls below the floor, beyond the opening: its
  // points lie at the stair's far end, and the nearest way to them may end at the
  // stairwell's closed side. From where the robot saw them, the opening lies between, and
  // it was mapped free by the rays that passed over it: the path from there goes in by the
  // stair's open end.
  if (run_.via) {
    const double reached_m = config_.frontiers.reached_radius_m;
    if ((*run_.via - robot_.position()).norm() > reached_m) {
      if (auto a = path_.go_to(map, *run_.via, reached_m)) return a;
    }
    run_.via.reset();  // there, or no way there: on to the stair's points
    path_.reset();
  }
  const Eigen::Vector2d d = run_.stair - robot_.position();
  if (d.norm() > run_.approach_radius_m) return path_.go_to(map, run_.stair, run_.approach_radius_m);
  run_.phase = StairPhase::Climb;
  run_.climb_heading = run_.heading.value_or(std::atan2(d.y(), d.x()));
  run_.phase_start = robot_.step;
  arrived = true;
  return std::nullopt;
}

bool StairController::stair_failed(const Eigen::Vector2d& position) const {
  return std::any_of(failed_stairs_.begin(), failed_stairs_.end(), [&](const FailedStair& failed) {
    return failed.floor == maps_.index() && (failed.position - position).norm() <= config_.stairs.merge_radius_m;
  });
}

std::optional<int> StairController::floor_rank(int index, std::set<int>& seen) const {
  const FloorState* there = maps_.floor(index);
  if (!there) return 0;                                                // not visited yet
  if (!there->exhausted && !gave_up(there->last_stall)) return 1;      // left while area still came
  seen.insert(index);
  std::optional<int> best;
  for (const StairLandmark& s : there->stairs()) {
    if (seen.count(s.to_floor)) continue;
    const auto rank = floor_rank(s.to_floor, seen);
    if (rank && (!best || *rank < *best)) best = rank;
  }
  return best;
}

bool StairController::may_return() const {
  const FloorState& f = maps_.here();
  // Going back is worth its stairs only when this floor gave up; a floor left for lack of a
  // cue while this one also lacks one would only trade places. A floor that stalls by its gain
  // while a frontier still shows a cue is kept: the floors it would return to were left for
  // showing none, and a robot that had climbed to the goal's floor went back down from it
  // (docs/reactive_base.md, "When each floor rule fires"). Nor on its first such stall: the
  // floor gets a window of the stair search first, for a floor not yet seen. With its cues
  // searched (frontiers.searched_views), a floor upstairs stalled before its stair up was seen,
  // and the robot went back to the floor it came from (hm3d-like hm3d-b18: 48 of 87 robots
  // ended on the start floor, the goal on the two above).
  return f.last_stall == FloorStallCause::NoFrontier ||
         (f.last_stall == FloorStallCause::NoGain && !shows_cue(f, config_.triggers) && f.stalls_here >= 2);
}

std::optional<int> StairController::base_floor_choice() const {
  if (active()) return std::nullopt;
  const bool returning_allowed = may_return();
  std::optional<int> choice;
  int best_rank = 0;
  double best_distance = INFINITY;
  for (const StairLandmark& s : maps_.here().stairs()) {
    if (stair_failed(s.position)) continue;
    std::set<int> seen{maps_.index()};
    const auto rank = floor_rank(s.to_floor, seen);
    if (!rank || (*rank > 0 && !returning_allowed)) continue;
    const double d = (s.position - robot_.position()).norm();
    if (!choice || *rank < best_rank || (*rank == best_rank && d < best_distance)) {
      choice = s.to_floor;
      best_rank = *rank;
      best_distance = d;
    }
  }
  return choice;
}

void StairController::collect_open(int index, bool may_return, std::set<int>& seen, std::set<int>& open) const {
  const FloorState* there = maps_.floor(index);
  if (!there) {  // not visited yet
    open.insert(index);
    return;
  }
  if (!there->exhausted && !gave_up(there->last_stall)) {  // left while area still came
    if (may_return) open.insert(index);
    return;
  }
  seen.insert(index);  // gave up: only the floors it leads to
  for (const StairLandmark& s : there->stairs()) {
    if (!seen.count(s.to_floor)) collect_open(s.to_floor, may_return, seen, open);
  }
}

std::set<int> StairController::open_floors() const {
  std::set<int> open;
  if (active()) return open;
  const bool returning_allowed = may_return();
  for (const StairLandmark& s : maps_.here().stairs()) {
    if (stair_failed(s.position)) continue;
    std::set<int> seen{maps_.index()};
    collect_open(s.to_floor, returning_allowed, seen, open);
  }
  return open;
}

}  // namespace fsnav::reactive_base
