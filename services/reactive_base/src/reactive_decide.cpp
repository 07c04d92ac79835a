// ReactiveBase, decision half: arbiter, motion toward the chosen target, stair FSM, recovery.
#include <spdlog/spdlog.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <set>

#include "fsnav/reactive/reactive_base.hpp"

namespace fsnav::reactive {
namespace {

constexpr double kStairUpHeight = 0.2;
constexpr int kMaxArbitrationRounds = 6;
constexpr int kRecoveryHeadings = 12;
constexpr double kRecoveryProbeM = 2.0;
constexpr int kGoalRetrySteps = 30;

}  // namespace

Decision ReactiveBase::decide() {
  apply_unanswered_triggers();
  // Candidates the gate did not answer by now are fused as VLFM would (fail-open).
  while (!pending_.empty()) resolve_gate(pending_.begin()->first, GateOutcome::FailOpen);

  ControlMode mode = ControlMode::Stopped;
  StopReason reason = StopReason::None;
  Eigen::Vector2d target = position();
  ActionKind action = ActionKind::TurnLeft;
  if (have_pose_) {
    for (int round = 0; round < kMaxArbitrationRounds; ++round) {
      FloorState& f = here();
      const bool goal = !goal_unreachable_ && f.goals.nearest_confirmed(pose_.x, pose_.y) != nullptr;
      const ArbiterInputs in{!macro_.empty(),  stairs_.phase != StairPhase::Idle, goal, persistent_valid(),
                             f.scan_remaining > 0, !f.frontiers.empty()};
      const Authority authority = arbitrate(in);
      bool retry = false;
      action = act(authority, mode, reason, target);
      // act() signals a source that could not act this step with mode Deliberating: re-arbitrate.
      retry = mode == ControlMode::Deliberating;
      if (!retry) break;
    }
    if (mode == ControlMode::Deliberating) {
      mode = ControlMode::Recovery;
      action = ActionKind::TurnLeft;
    }
  } else {
    mode = ControlMode::Recovery;  // no valid pose yet: look around
  }
  if (deliberated_ && mode != ControlMode::Stopped) mode = ControlMode::Deliberating;
  last_action_ = action;

  Decision d;
  d.action = action;
  d.stop_reason = reason;
  d.counters = counters_;
  d.trace = StepTraceOut{step_, pose_, floor_index_, mode, target.x(), target.y(), action, !raised_.empty(),
                         raised_.empty() ? TriggerKind::ContactStall : raised_.front()};
  if (action == ActionKind::Stop) {
    spdlog::info("step {}: STOP ({})", step_, reason == StopReason::GoalReached ? "goal reached" : "no frontier");
  }
  return d;
}

ActionKind ReactiveBase::act(Authority authority, ControlMode& mode, StopReason& reason, Eigen::Vector2d& target) {
  FloorState& f = here();
  // Deliberating here means "this source cannot act: arbitrate again".
  mode = ControlMode::Deliberating;
  switch (authority) {
    case Authority::RecoveryMacro: {
      mode = ControlMode::Recovery;
      const ActionKind a = macro_.front();
      macro_.pop_front();
      return a;
    }
    case Authority::StairFsm:
      if (auto a = act_stairs(target)) {
        mode = ControlMode::Stairs;
        return *a;
      }
      fail_stairs();
      return ActionKind::TurnLeft;
    case Authority::Goal:
      if (auto a = act_goal(target, reason)) {
        mode = *a == ActionKind::Stop ? ControlMode::Stopped : ControlMode::Goal;
        return *a;
      }
      goal_unreachable_ = true;  // retried once the map has changed (see act_frontier)
      return ActionKind::TurnLeft;
    case Authority::PersistentTarget: {
      target = persistent_->position;
      if ((target - position()).norm() <= config_.frontiers.reached_radius_m) {
        persistent_.reset();
        return ActionKind::TurnLeft;
      }
      if (auto a = go_to(target, config_.frontiers.reached_radius_m)) {
        mode = ControlMode::PersistentTarget;
        return *a;
      }
      spdlog::info("step {}: persistent target unreachable, dropped", step_);
      persistent_.reset();
      return ActionKind::TurnLeft;
    }
    case Authority::Scan:
      mode = ControlMode::Scan;
      --f.scan_remaining;
      return ActionKind::TurnLeft;
    case Authority::Frontier:
      if (auto a = act_frontier(target)) {
        mode = ControlMode::Frontier;
        return *a;
      }
      return ActionKind::TurnLeft;
    case Authority::None: break;
  }
  // Nothing to explore on this floor: lift temporary suppressions first (the base's own
  // recovery), then try another floor, then stop.
  const bool had_suppressions = std::erase_if(suppressions_, [&](const auto& s) {
    return s.floor == floor_index_ && s.until_step != LONG_MAX && s.until_step > step_;
  }) > 0;
  if (had_suppressions || goal_unreachable_) {
    goal_unreachable_ = false;
    mode = ControlMode::Recovery;
    return ActionKind::TurnLeft;
  }
  f.exhausted = true;
  if (start_stairs(std::nullopt)) {
    if (auto a = act_stairs(target)) {
      mode = ControlMode::Stairs;
      return *a;
    }
    fail_stairs();
  }
  mode = ControlMode::Stopped;
  reason = StopReason::NoFrontier;
  return ActionKind::Stop;
}

std::optional<ActionKind> ReactiveBase::go_to(const Eigen::Vector2d& goal, double radius_m, double goal_tolerance_m) {
  const OccupancyMap& map = here().occupancy;
  bool replan = !path_ || (path_goal_ - goal).norm() > goal_tolerance_m ||
                step_ - path_step_ >= config_.planner.replan_interval;
  if (!replan) {
    replan = std::any_of(path_->cells.begin(), path_->cells.end(),
                         [&](const Cell& c) { return map.state(c) == CellState::Obstacle; });
  }
  if (replan) {
    path_ = planner_.plan(map, position(), goal, radius_m);
    path_goal_ = goal;
    path_step_ = step_;
  }
  if (!path_) return std::nullopt;
  if (path_->points.size() < 2) {
    const Eigen::Vector2d d = goal - position();
    return face(pose_.yaw, std::atan2(d.y(), d.x()), config_.planner.turn_threshold_rad);
  }
  return follow_path(*path_, map, pose_.x, pose_.y, pose_.yaw, config_.planner);
}

std::optional<ActionKind> ReactiveBase::act_goal(Eigen::Vector2d& target, StopReason& reason) {
  const ObjectInstance* goal = here().goals.nearest_confirmed(pose_.x, pose_.y);
  // The instance's nearest observed point is what the success distance is measured to.
  Eigen::Vector2d nearest = goal->centroid.head<2>();
  double best = INFINITY;
  for (const Eigen::Vector2d& p : goal->footprint) {
    const double d = (p - position()).norm();
    if (d < best) {
      best = d;
      nearest = p;
    }
  }
  target = nearest;
  // Blocked on its way in (furniture around the object, the navigable margin), the robot stops
  // where it is if that is within the success distance already; it used to push against the
  // obstacle until the step limit, 0.94-1.0 m from a toilet it could not get nearer to
  // (gibson-train Forkland:13).
  const bool blocked_within_success = last_forward_blocked_ && best <= config_.behaviour.success_distance_m;
  if (best <= config_.behaviour.stop_distance_m || blocked_within_success) {
    if (in_view(*goal)) {
      reason = StopReason::GoalReached;
      return ActionKind::Stop;
    }
    const Eigen::Vector2d d = goal->centroid.head<2>() - position();
    const ActionKind turn = face(pose_.yaw, std::atan2(d.y(), d.x()), config_.planner.turn_threshold_rad);
    return turn == ActionKind::MoveForward ? ActionKind::TurnLeft : turn;
  }
  // The nearest point shifts a little every step; only a real move of it forces a replan.
  return go_to(nearest, std::max(0.1, config_.behaviour.stop_distance_m - 0.15), 0.5);
}

std::optional<ActionKind> ReactiveBase::act_frontier(Eigen::Vector2d& target) {
  FloorState& f = here();
  goal_unreachable_ = false;  // the map moved on: a known goal gets another chance next step
  std::vector<Frontier>& candidates = f.frontiers;
  // Keep following the current frontier if it still exists and is not reached.
  const Frontier* current = followed_frontier();
  for (size_t attempt = 0; attempt < 3 && !candidates.empty(); ++attempt) {
    const double weight = config_.frontiers.distance_weight_per_m;
    auto best = best_frontier(candidates, weight);
    const Frontier* chosen = &*best;
    if (current && frontier_utility(*best, weight) <= frontier_utility(*current, weight) + config_.frontiers.switch_margin) {
      chosen = current;
    }
    if (auto a = go_to(chosen->waypoint, config_.frontiers.reached_radius_m / 2)) {
      frontier_target_ = *chosen;
      target = chosen->waypoint;
      return a;
    }
    // Unreachable: suppress it for a while and try the next best.
    suppress(chosen->waypoint, 0.3, step_ + config_.behaviour.suppress_steps);
    const uint32_t dropped = chosen->id;
    std::erase_if(candidates, [&](const Frontier& c) { return c.id == dropped; });
    current = nullptr;
    frontier_target_.reset();
  }
  return std::nullopt;
}

bool ReactiveBase::start_stairs(std::optional<int> wanted_floor) {
  const StairLandmark* best = nullptr;
  double best_distance = INFINITY;
  const auto landmarks = here().stairs(kStairUpHeight);
  for (const StairLandmark& s : landmarks) {
    const int destination = s.to_floor;
    // A floor with no stair from here to it is reached by way of the floors between: a stair
    // toward it is taken when none leads there, the nearest of those that do when some do.
    const bool toward = wanted_floor && (destination - floor_index_) * (*wanted_floor - floor_index_) > 0;
    if (wanted_floor && !toward) continue;
    const double penalty = wanted_floor && destination != *wanted_floor ? 1e6 : 0.0;
    std::set<int> seen{floor_index_};
    if (!wanted_floor && !worth_visiting(destination, seen)) continue;
    const double d = (s.position - position()).norm() + penalty;
    if (!stair_failed(s.position) && d < best_distance) {
      best_distance = d;
      best = &s;
    }
  }
  if (!best) return false;
  // A passage is approached to its level point, close enough that its heading walks onto the stair.
  const double radius = best->heading ? config_.behaviour.forward_m : config_.stairs.approach_radius_m;
  stairs_ = StairRun{StairPhase::Approach, best->position, floor_index_, 0, step_, best->heading, radius, best->seen_from};
  path_.reset();
  spdlog::info("step {}: stairs at ({:.2f}, {:.2f}) toward floor {}{}", step_, best->position.x(), best->position.y(),
               best->to_floor, best->heading ? " (a passage taken before)" : "");
  return true;
}

bool ReactiveBase::worth_visiting(int index, std::set<int>& seen) const {
  const FloorState* there = floor(index);
  if (!there || !there->exhausted) return true;  // not visited, or something left there
  seen.insert(index);
  // An exhausted floor is worth passing through to one that is not.
  for (const StairLandmark& s : there->stairs(kStairUpHeight)) {
    if (!seen.count(s.to_floor) && worth_visiting(s.to_floor, seen)) return true;
  }
  return false;
}

void ReactiveBase::fail_stairs() {
  spdlog::info("step {}: stairs at ({:.2f}, {:.2f}) did not change the floor", step_, stairs_.stair.x(),
               stairs_.stair.y());
  failed_stairs_.push_back(FailedStair{stairs_.from_floor, stairs_.stair});
  // The steps of the run tell nothing of what staying on the floor yields: judged again over
  // a fresh window (else the failed run itself reads as a floor that gave up).
  here().explored_history.clear();
  stairs_ = StairRun{};
  path_.reset();
}

std::optional<ActionKind> ReactiveBase::act_stairs(Eigen::Vector2d& target) {
  target = stairs_.stair;
  const long elapsed = step_ - stairs_.phase_start;
  if (stairs_.phase == StairPhase::Approach) {
    if (elapsed > config_.stairs.approach_max_steps) return std::nullopt;
    // A stair down is seen as the stairwell's walls below the floor, beyond the opening: its
    // points lie at the stair's far end, and the nearest way to them may end at the
    // stairwell's closed side. From where the robot saw them, the opening lies between, and
    // it was mapped free by the rays that passed over it: the path from there goes in by the
    // stair's open end.
    if (stairs_.via) {
      const double reached_m = config_.frontiers.reached_radius_m;
      if ((*stairs_.via - position()).norm() > reached_m) {
        if (auto a = go_to(*stairs_.via, reached_m)) return a;
      }
      stairs_.via.reset();  // there, or no way there: on to the stair's points
      path_.reset();
    }
    const Eigen::Vector2d d = stairs_.stair - position();
    if (d.norm() > stairs_.approach_radius_m) return go_to(stairs_.stair, stairs_.approach_radius_m);
    stairs_.phase = StairPhase::Climb;
    stairs_.climb_heading = stairs_.heading.value_or(std::atan2(d.y(), d.x()));
    stairs_.phase_start = step_;
  }
  if (step_ - stairs_.phase_start > config_.stairs.climb_max_steps) return std::nullopt;
  // Climbing: hold the heading onto the stairs; the map is not used (the ramp looks like an obstacle).
  return face(pose_.yaw, stairs_.climb_heading, config_.planner.turn_threshold_rad);
}

void ReactiveBase::queue_base_recovery() {
  // Head for the direction with the longest clear run not tried yet, then move a few steps.
  const double best_heading = base_recovery_heading();
  tried_headings_.push_back(static_cast<float>(best_heading));
  DeliberatorCommand escape;
  escape.heading_rad = static_cast<float>(best_heading);
  queue_escape(escape);
  spdlog::info("step {}: base recovery toward heading {:.2f} rad", step_, best_heading);
}

double ReactiveBase::base_recovery_heading() const {
  const OccupancyMap& map = floors_.at(floor_index_)->occupancy;
  double best_heading = pose_.yaw + M_PI;
  double best_run = -1;
  for (int k = 0; k < kRecoveryHeadings; ++k) {
    const double heading = wrap_angle(pose_.yaw + k * 2 * M_PI / kRecoveryHeadings);
    const bool tried = std::any_of(tried_headings_.begin(), tried_headings_.end(), [&](float h) {
      return std::abs(wrap_angle(h - heading)) < M_PI / kRecoveryHeadings;
    });
    if (tried) continue;
    double run = 0;
    for (; run < kRecoveryProbeM; run += map.transform().resolution) {
      const Cell c = map.transform().world_to_cell(pose_.x + run * std::cos(heading), pose_.y + run * std::sin(heading));
      if (!map.contains(c) || map.state(c) == CellState::Obstacle || (run > 0.3 && map.inflated(c))) break;
    }
    if (run > best_run) {
      best_run = run;
      best_heading = heading;
    }
  }
  return best_heading;
}

bool ReactiveBase::stair_failed(const Eigen::Vector2d& position) const {
  return std::any_of(failed_stairs_.begin(), failed_stairs_.end(), [&](const FailedStair& failed) {
    return failed.floor == floor_index_ && (failed.position - position).norm() <= config_.stairs.merge_radius_m;
  });
}

std::optional<int> ReactiveBase::floor_rank(int index, std::set<int>& seen) const {
  const FloorState* there = floor(index);
  if (!there) return 0;                                                // not visited yet
  if (!there->exhausted && !gave_up(there->last_stall)) return 1;      // left while area still came
  seen.insert(index);
  std::optional<int> best;
  for (const StairLandmark& s : there->stairs(kStairUpHeight)) {
    if (seen.count(s.to_floor)) continue;
    const auto rank = floor_rank(s.to_floor, seen);
    if (rank && (!best || *rank < *best)) best = rank;
  }
  return best;
}

std::optional<int> ReactiveBase::base_floor_choice() const {
  if (stairs_.phase != StairPhase::Idle) return std::nullopt;
  const FloorState& f = *floors_.at(floor_index_);
  // Going back is worth its stairs only when this floor gave up; a floor left for lack of a
  // cue while this one also lacks one would only trade places.
  const bool may_return = gave_up(f.last_stall);
  std::optional<int> choice;
  int best_rank = 0;
  double best_distance = INFINITY;
  for (const StairLandmark& s : f.stairs(kStairUpHeight)) {
    if (stair_failed(s.position)) continue;
    std::set<int> seen{floor_index_};
    const auto rank = floor_rank(s.to_floor, seen);
    if (!rank || (*rank > 0 && !may_return)) continue;
    const double d = (s.position - position()).norm();
    if (!choice || *rank < best_rank || (*rank == best_rank && d < best_distance)) {
      choice = s.to_floor;
      best_rank = *rank;
      best_distance = d;
    }
  }
  return choice;
}

void ReactiveBase::note_fallback(FallbackCause cause) {
  // A command that commands nothing without saying why is the loop declining.
  const FallbackCause counted = cause == FallbackCause::None ? FallbackCause::Declined : cause;
  ++counters_.fallbacks;
  ++counters_.fallback_causes[static_cast<size_t>(counted)];
  if (TriggerOutcome* outcome = unresolved_outcome(std::nullopt)) {
    outcome->resolution = TriggerResolution::Fallback;
    outcome->fallback = counted;
  }
}

void ReactiveBase::queue_escape(const DeliberatorCommand& command) {
  macro_.clear();
  path_.reset();
  frontier_target_.reset();
  if (!command.macro.empty()) {
    macro_.assign(command.macro.begin(), command.macro.end());
    return;
  }
  const double error = wrap_angle(command.heading_rad - pose_.yaw);
  const int turns = static_cast<int>(std::lround(std::abs(error) / config_.behaviour.turn_rad));
  for (int i = 0; i < turns; ++i) macro_.push_back(error > 0 ? ActionKind::TurnLeft : ActionKind::TurnRight);
  for (int i = 0; i < config_.behaviour.recovery_forward_steps; ++i) macro_.push_back(ActionKind::MoveForward);
}

void ReactiveBase::apply_unanswered_triggers() {
  for (TriggerKind kind : raised_) {
    if (std::find(answered_.begin(), answered_.end(), kind) != answered_.end()) continue;
    if (kind == TriggerKind::ContactStall || kind == TriggerKind::NoDisplacement) queue_base_recovery();
    // Nobody decided the floor question: the base's own answer is to take known stairs to a
    // floor it has not been on, or back to one left for lack of a cue (otherwise a floor whose
    // frontiers never run out, e.g. ones it cannot reach, holds it for the whole episode).
    if (kind == TriggerKind::FloorStall) {
      if (const auto destination = base_floor_choice()) start_stairs(*destination);
    }
  }
  answered_ = raised_;  // handled once
}

}  // namespace fsnav::reactive
