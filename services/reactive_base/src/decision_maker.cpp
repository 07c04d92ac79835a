// DecisionMaker: the arbiter and the motion of the source in authority.
#include "fsnav/reactive_base/decision_maker.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "fsnav/common/geometry.hpp"
#include "fsnav/reactive_base/frontiers.hpp"
#include "fsnav/reactive_base/planner.hpp"

namespace fsnav::reactive_base {
namespace {

// A source that cannot act hands over to the next one; this many hand-overs end in a turn.
constexpr int kMaxArbitrationRounds = 6;
constexpr int kRecoveryHeadings = 12;
constexpr double kRecoveryProbeM = 2.0;
// Frames facing its instance near enough in which a second look waits for the detector to fire.
constexpr int kSecondLookFacingFrames = 2;
// How much nearer than `vetoed_from - second_look_closer_m` the robot walks: the path ends
// within its radius, and the ledger needs the full margin.
constexpr double kSecondLookSlackM = 0.25;

}  // namespace

DecisionMaker::Choice DecisionMaker::choose() {
  Choice choice;
  choice.target = robot_.position();
  if (!robot_.have_pose) {
    choice.mode = ControlMode::Recovery;  // no valid pose yet: look around
    last_action_ = choice.action;
    return choice;
  }
  for (int round = 0; round < kMaxArbitrationRounds; ++round) {
    const FloorState& f = maps_.here();
    const ArbiterInputs in{!macro_.empty(),    stairs_.active(),        goal_known(),
                           second_look_near(), persistent_valid(),      f.scan_remaining > 0,
                           !f.frontiers.empty()};
    act(arbitrate(in), choice);
    // act() signals a source that could not act this step with mode Deliberating: re-arbitrate.
    if (choice.mode != ControlMode::Deliberating) break;
  }
  if (choice.mode == ControlMode::Deliberating) {
    choice.mode = ControlMode::Recovery;
    choice.action = ActionKind::TurnLeft;
  }
  last_action_ = choice.action;
  return choice;
}

// A source that acted sets the step's action and mode; false when it could not act.
bool DecisionMaker::Choice::take(std::optional<ActionKind> a, ControlMode source_mode) {
  if (!a) return false;
  action = *a;
  mode = source_mode;
  return true;
}

void DecisionMaker::act(Authority authority, Choice& choice) {
  // Deliberating here means "this source cannot act: arbitrate again".
  choice.mode = ControlMode::Deliberating;
  choice.action = ActionKind::TurnLeft;
  switch (authority) {
    case Authority::RecoveryMacro:
      choice.take(macro_.front(), ControlMode::Recovery);
      macro_.pop_front();
      return;
    case Authority::StairFsm:
      if (!choice.take(stairs_.act(choice.target), ControlMode::Stairs)) stairs_.fail();
      return;
    case Authority::Goal:
      if (choice.take(act_goal(choice.target, choice.reason), ControlMode::Goal)) {
        if (choice.action == ActionKind::Stop) choice.mode = ControlMode::Stopped;
        return;
      }
      goal_unreachable_ = true;  // retried once the map has changed (see act_frontier)
      return;
    case Authority::SecondLook: choice.take(act_second_look(choice.target), ControlMode::Goal); return;
    case Authority::PersistentTarget: choice.take(act_persistent(choice.target), ControlMode::PersistentTarget); return;
    case Authority::Scan:
      choice.mode = ControlMode::Scan;
      --maps_.here().scan_remaining;
      return;
    case Authority::Frontier: choice.take(act_frontier(choice.target), ControlMode::Frontier); return;
    case Authority::None: break;
  }
  act_on_nothing(choice);
}

void DecisionMaker::act_on_nothing(Choice& choice) {
  // Nothing to explore on this floor: lift temporary suppressions first (the base's own
  // recovery), then try another floor, then stop.
  const bool had_suppressions = suppression_.lift_temporary(maps_.index(), robot_.step);
  if (had_suppressions || goal_unreachable_) {
    goal_unreachable_ = false;
    choice.mode = ControlMode::Recovery;
    return;
  }
  maps_.here().exhausted = true;
  if (stairs_.start(std::nullopt)) {
    if (choice.take(stairs_.act(choice.target), ControlMode::Stairs)) return;
    stairs_.fail();
  }
  choice.mode = ControlMode::Stopped;
  choice.reason = StopReason::NoFrontier;
  choice.action = ActionKind::Stop;
}

std::optional<ActionKind> DecisionMaker::go_to(const Eigen::Vector2d& goal, double radius_m, double goal_tolerance_m) {
  return path_.go_to(maps_.here().occupancy, goal, radius_m, goal_tolerance_m);
}

std::optional<ActionKind> DecisionMaker::act_goal(Eigen::Vector2d& target, StopReason& reason) {
  const Pose3& pose = robot_.pose;
  const ObjectInstance* goal = maps_.here().goals.nearest_confirmed(pose.x, pose.y);
  // The instance's nearest observed point is what the success distance is measured to.
  Eigen::Vector2d nearest = goal->centroid.head<2>();
  double best = INFINITY;
  for (const Eigen::Vector2d& p : goal->footprint) {
    const double d = (p - robot_.position()).norm();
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
  const bool blocked_within_success = maps_.last_forward_blocked() && best <= config_.behaviour.success_distance_m;
  if (best <= config_.behaviour.stop_distance_m || blocked_within_success) {
    if (in_view(*goal)) {
      reason = StopReason::GoalReached;
      return ActionKind::Stop;
    }
    const Eigen::Vector2d d = goal->centroid.head<2>() - robot_.position();
    const ActionKind turn = face(pose.yaw, std::atan2(d.y(), d.x()), config_.planner.turn_threshold_rad);
    return turn == ActionKind::MoveForward ? ActionKind::TurnLeft : turn;
  }
  // The nearest point shifts a little every step; only a real move of it forces a replan.
  return go_to(nearest, std::max(0.1, config_.behaviour.stop_distance_m - 0.15), 0.5);
}

bool DecisionMaker::second_look_near() {
  if (second_look_ && ledger_.second_look_due(second_look_->look.entry)) return true;
  second_look_.reset();
  if (auto look = ledger_.second_look_near(maps_.index(), robot_.position())) {
    second_look_ = PursuedLook{*look, robot_.step};
    spdlog::debug("step {}: second look at an unsure veto at ({:.2f}, {:.2f})", robot_.step, look->position.x(),
                  look->position.y());
  }
  return second_look_.has_value();
}

// Walks up to the instance and faces it; the ledger asks the gate again at its next detection
// from near enough, and that verdict ends the look (second_look_near() finds it taken).
std::optional<ActionKind> DecisionMaker::act_second_look(Eigen::Vector2d& target) {
  PursuedLook& pursued = *second_look_;
  const GateConfig& gate = config_.gate;
  target = pursued.look.position;
  if (robot_.step - pursued.started_step > gate.second_look_max_steps) return give_up_second_look("took too long");
  const Eigen::Vector2d to = pursued.look.position - robot_.position();
  const double near_enough =
      std::max(gate.second_look_view_m, pursued.look.vetoed_from_m - gate.second_look_closer_m - kSecondLookSlackM);
  if (to.norm() > near_enough) {
    const auto action = go_to(pursued.look.position, near_enough, 0.3);
    return action ? action : give_up_second_look("unreachable");
  }
  const ActionKind turn = face(robot_.pose.yaw, std::atan2(to.y(), to.x()), config_.planner.turn_threshold_rad);
  if (turn != ActionKind::MoveForward) return turn;
  // In view (this step's frame showed it) and not detected: a step nearer, while that keeps the
  // whole object in the crop, for another frame.
  if (++pursued.facing_steps >= kSecondLookFacingFrames || to.norm() <= gate.second_look_view_m + kSecondLookSlackM) {
    return give_up_second_look("not detected");
  }
  return ActionKind::MoveForward;
}

std::nullopt_t DecisionMaker::give_up_second_look(const char* why) {
  spdlog::debug("step {}: second look given up: {}", robot_.step, why);
  ledger_.give_up_second_look(second_look_->look.entry);
  second_look_.reset();
  return std::nullopt;
}

std::optional<ActionKind> DecisionMaker::act_persistent(Eigen::Vector2d& target) {
  target = persistent_->position;
  if ((target - robot_.position()).norm() <= config_.frontiers.reached_radius_m) {
    persistent_.reset();
    return std::nullopt;
  }
  if (auto a = go_to(target, config_.frontiers.reached_radius_m)) return a;
  spdlog::info("step {}: persistent target unreachable, dropped", robot_.step);
  persistent_.reset();
  return std::nullopt;
}

std::optional<ActionKind> DecisionMaker::act_frontier(Eigen::Vector2d& target) {
  goal_unreachable_ = false;  // the map moved on: a known goal gets another chance next step
  std::vector<Frontier>& candidates = maps_.here().frontiers;
  // Keep following the current frontier if it still exists and is not reached.
  const Frontier* current = followed_frontier();
  for (size_t attempt = 0; attempt < 3 && !candidates.empty(); ++attempt) {
    const FrontierConfig& ranking = config_.frontiers;
    auto best = best_frontier(candidates, ranking);
    const Frontier* chosen = &*best;
    if (current && frontier_utility(*best, ranking) <= frontier_utility(*current, ranking) + ranking.switch_margin) {
      chosen = current;
    }
    if (auto a = go_to(chosen->waypoint, config_.frontiers.reached_radius_m / 2)) {
      frontier_target_ = *chosen;
      target = chosen->waypoint;
      return a;
    }
    // Unreachable: suppress it for a while and try the next best.
    suppression_.suppress(chosen->waypoint, 0.3, robot_.step + config_.behaviour.suppress_steps, maps_.index(),
                          robot_.step);
    const uint32_t dropped = chosen->id;
    std::erase_if(candidates, [&](const Frontier& c) { return c.id == dropped; });
    current = nullptr;
    frontier_target_.reset();
  }
  return std::nullopt;
}

void DecisionMaker::follow(const DeliberatorCommand& command, bool chosen_frontier) {
  switch (command.kind) {
    case CommandKind::PersistentTarget: {
      const Eigen::Vector2d target(command.target_x, command.target_y);
      persistent_ = PersistentTarget{target, command.target_floor,
                                     robot_.step + std::max<long>(1, command.validity_steps), chosen_frontier};
      path_.reset();
      break;
    }
    case CommandKind::EscapeMacro: queue_escape(command); break;
    case CommandKind::DisableRegion:
      suppression_.suppress(Eigen::Vector2d(command.target_x, command.target_y), command.region_radius_m,
                            TargetSuppression::kForever, maps_.index(), robot_.step);
      frontier_target_.reset();
      path_.reset();
      break;
    case CommandKind::ChangeFloor: stairs_.start(command.target_floor); break;
    case CommandKind::None: break;
  }
}

void DecisionMaker::give_up_target() {
  if (frontier_target_) {
    suppression_.suppress(frontier_target_->waypoint, config_.behaviour.suppress_radius_m,
                          robot_.step + config_.behaviour.suppress_steps, maps_.index(), robot_.step);
  }
  frontier_target_.reset();
  path_.reset();
}

void DecisionMaker::queue_base_recovery() {
  // Head for the direction with the longest clear run not tried yet, then move a few steps.
  const double best_heading = base_recovery_heading();
  tried_headings_.push_back(static_cast<float>(best_heading));
  DeliberatorCommand escape;
  escape.heading_rad = static_cast<float>(best_heading);
  queue_escape(escape);
  spdlog::info("step {}: base recovery toward heading {:.2f} rad", robot_.step, best_heading);
}

double DecisionMaker::base_recovery_heading() const {
  const OccupancyMap& map = maps_.here().occupancy;
  const Pose3& pose = robot_.pose;
  double best_heading = pose.yaw + M_PI;
  double best_run = -1;
  for (int k = 0; k < kRecoveryHeadings; ++k) {
    const double heading = wrap_angle(pose.yaw + k * 2 * M_PI / kRecoveryHeadings);
    const bool tried = std::any_of(tried_headings_.begin(), tried_headings_.end(), [&](float h) {
      return std::abs(wrap_angle(h - heading)) < M_PI / kRecoveryHeadings;
    });
    if (tried) continue;
    double run = 0;
    for (; run < kRecoveryProbeM; run += map.transform().resolution) {
      const Cell c = map.transform().world_to_cell(pose.x + run * std::cos(heading), pose.y + run * std::sin(heading));
      if (!map.contains(c) || map.state(c) == CellState::Obstacle || (run > 0.3 && map.inflated(c))) break;
    }
    if (run > best_run) {
      best_run = run;
      best_heading = heading;
    }
  }
  return best_heading;
}

void DecisionMaker::queue_escape(const DeliberatorCommand& command) {
  macro_.clear();
  path_.reset();
  frontier_target_.reset();
  if (!command.macro.empty()) {
    macro_.assign(command.macro.begin(), command.macro.end());
    return;
  }
  const double error = wrap_angle(command.heading_rad - robot_.pose.yaw);
  const int turns = static_cast<int>(std::lround(std::abs(error) / config_.behaviour.turn_rad));
  for (int i = 0; i < turns; ++i) macro_.push_back(error > 0 ? ActionKind::TurnLeft : ActionKind::TurnRight);
  for (int i = 0; i < config_.behaviour.recovery_forward_steps; ++i) macro_.push_back(ActionKind::MoveForward);
}

void DecisionMaker::on_floor_changed() {
  frontier_target_.reset();
  second_look_.reset();
  path_.reset();
  macro_.clear();
}

bool DecisionMaker::goal_known() const {
  return !goal_unreachable_ && maps_.here().goals.nearest_confirmed(robot_.pose.x, robot_.pose.y) != nullptr;
}

// A chosen frontier that is gone was explored (or suppressed): the choice is done. Pursued to
// its point instead, it held the robot on its way for up to the command's validity, a quarter
// of the steps spent on slow-layer targets (docs/reactive_base.md, "Deliberator targets").
bool DecisionMaker::persistent_valid() const {
  if (!persistent_ || persistent_->floor != maps_.index() || persistent_->until_step <= robot_.step) return false;
  return !persistent_->chosen_frontier || frontier_at(persistent_->position);
}

bool DecisionMaker::frontier_at(const Eigen::Vector2d& position) const {
  const auto& frontiers = maps_.here().frontiers;
  return std::any_of(frontiers.begin(), frontiers.end(), [&](const Frontier& f) {
    return (f.waypoint - position).norm() <= config_.frontiers.match_radius_m;
  });
}

const Frontier* DecisionMaker::followed_frontier() const {
  if (!frontier_target_) return nullptr;
  for (const Frontier& c : maps_.here().frontiers) {
    if (c.id != frontier_target_->id) continue;
    return (c.waypoint - robot_.position()).norm() <= config_.frontiers.reached_radius_m ? nullptr : &c;
  }
  return nullptr;
}

bool DecisionMaker::in_view(const ObjectInstance& instance) const {
  const Eigen::Vector2d d = instance.centroid.head<2>() - robot_.position();
  const double bearing = wrap_angle(std::atan2(d.y(), d.x()) - robot_.pose.yaw);
  return std::abs(bearing) <= robot_.view_hfov_rad / 2 && d.norm() <= robot_.view_max_depth_m;
}

}  // namespace fsnav::reactive_base
