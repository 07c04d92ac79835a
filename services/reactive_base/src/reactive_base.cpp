// ReactiveBase: the coordinator of one episode's parts, in the order of a step.
#include "fsnav/reactive_base/reactive_base.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "fsnav/reactive_base/detection.hpp"

namespace fsnav::reactive_base {
namespace {

// An instance's voxel counts as hidden when the depth at its pixel is this much in front of
// it: a voxel's mean sits within a voxel (0.2 m) of the surface the camera sees.
constexpr double kOcclusionToleranceM = 0.3;

bool finite_pose(const Pose3& p) {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z) && std::isfinite(p.yaw);
}

// A frame with a goal candidate has not searched what it shows, whatever the gate makes of
// the candidate (docs/reactive_base.md, "Searched rooms").
bool shows_goal_candidate(const StepInput& input, const std::string& goal, double min_score) {
  return std::any_of(input.detections.begin(), input.detections.end(),
                     [&](const DetectionInput& d) { return d.category == goal && d.score >= min_score; });
}

}  // namespace

ReactiveBase::Parts::Parts(const ReactiveConfig& config_in, EpisodeContext episode_in)
    : config(config_in),
      episode(std::move(episode_in)),
      maps(config, robot),
      path(config.planner, robot),
      stairs(config, robot, maps, path),
      gate(config.gate, robot, maps, counters),
      decision(config, robot, maps, stairs, path, suppression, gate.ledger()),
      memory(config.memory, episode.goal_category, robot),
      triggers(config, episode, robot, counters, TriggerManager::Parts{maps, stairs, decision, memory}) {}

ReactiveBase::ReactiveBase(const ReactiveConfig& config, EpisodeContext episode)
    : p_(std::make_unique<Parts>(config, std::move(episode))) {}

Decision ReactiveBase::step(const StepInput& input) {
  perceive(input);
  return decide();
}

PerceptionOutput ReactiveBase::perceive(const StepInput& input) {
  PerceptionOutput out;
  p_->robot.step = input.step;
  p_->triggers.begin_step();
  const double previous_yaw = p_->robot.pose.yaw;
  const Eigen::Vector2d previous_position = p_->robot.position();
  const int previous_floor = p_->maps.index();
  if (!take_pose(input, out)) return out;
  update_floor();

  std::vector<VisibleCell> visible;
  std::vector<ObjectSighting> context;
  StepRgb rgb(input, p_->images);  // decoded once, if the gate or a keyframe wants it
  const std::string view_error = validate_view(input.camera, input.depth_mm.size());
  const bool on_plane = p_->maps.on_floor_plane();
  if (!view_error.empty()) {
    out.input_errors.push_back(view_error + "; map update skipped");
  } else if (finite_pose(input.pose) && on_plane) {
    p_->robot.view_hfov_rad = input.camera.hfov_rad;
    p_->robot.view_max_depth_m = input.camera.max_depth_m;
    visible = p_->maps.map_view(input, shows_goal_candidate(input, p_->episode.goal_category, p_->config.objects.min_score));
    handle_detections(input, rgb, out, context);
  }
  if (p_->maps.index() == previous_floor &&
      p_->maps.map_collision(input, previous_yaw, previous_position, p_->decision.last_action(), p_->stairs.climbing())) {
    p_->decision.replan();
  }
  p_->maps.mark_footprint();
  p_->maps.update_frontiers(p_->memory.keyframe_id(), p_->suppression);
  if (view_error.empty() && on_plane) {
    p_->memory.write(input, rgb, p_->maps.index(), p_->maps.here().occupancy.transform(), visible, context, out);
  }
  p_->triggers.detect(input, out);
  for (const std::string& e : out.input_errors) spdlog::warn("step {}: {}", p_->robot.step, e);
  return out;
}

bool ReactiveBase::take_pose(const StepInput& input, PerceptionOutput& out) {
  if (finite_pose(input.pose)) {
    p_->robot.pose = input.pose;
    p_->robot.have_pose = true;
  } else {
    out.input_errors.push_back("pose is not finite; keeping the last pose and skipping the map update");
  }
  return p_->robot.have_pose;
}

void ReactiveBase::update_floor() {
  if (!p_->maps.update_floor(p_->decision.last_action())) return;
  // Whatever the robot pursued, by stairs or not, lies on the floor it left.
  p_->stairs.end_run();
  p_->decision.on_floor_changed();
}

void ReactiveBase::handle_detections(const StepInput& input, StepRgb& rgb, PerceptionOutput& out,
                                     std::vector<ObjectSighting>& context) {
  p_->gate.begin_frame();
  const auto& stair_categories = p_->config.stairs.categories;
  // A stair that leads down lies below the floor: its points are not dropped as floor.
  ObjectConfig stair_objects = p_->config.objects;
  stair_objects.min_point_height_m = -INFINITY;
  FloorState& here = p_->maps.here();
  here.goals.count_views([&](const Eigen::Vector3d& p) {
    return in_clear_view(input.camera, p_->robot.pose, input.depth_mm, p, p_->config.objects.evidence_range_m,
                         kOcclusionToleranceM);
  });
  for (const DetectionInput& d : input.detections) {
    const std::string problem = validate_detection(d, input.camera);
    if (!problem.empty()) {
      out.input_errors.push_back(problem + "; detection skipped");
      continue;
    }
    if (d.score < p_->config.objects.min_score) continue;
    const bool stair = std::find(stair_categories.begin(), stair_categories.end(), d.category) != stair_categories.end();
    const auto points =
        detection_points(d, input.camera, p_->robot.pose, input.depth_mm, stair ? stair_objects : p_->config.objects);
    if (points.empty()) continue;  // no depth inside the mask (or box): nothing to place
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
    for (const auto& p : points) centroid += p;
    centroid /= static_cast<double>(points.size());
    if (stair) {
      here.stairs_seen.add_detection(points, d.score, p_->robot.position());
      continue;
    }
    context.push_back(ObjectSighting{d.category, centroid.x(), centroid.y(), centroid.z(), d.score});
    if (d.category == p_->episode.goal_category) p_->gate.goal_detection(input, rgb, d, points, centroid, out);
  }
}

void ReactiveBase::apply_command(TriggerKind answered, const DeliberatorCommand& command) {
  if (!p_->triggers.take_command(answered, command)) return;  // a fallback: decide() answers
  if (command.kind == CommandKind::PersistentTarget && answered == TriggerKind::FrontierExhaustion) {
    ++p_->counters.rescans_yielding;
    // Arriving there should regenerate frontiers: lift suppressions near the goal.
    p_->suppression.lift_near(Eigen::Vector2d(command.target_x, command.target_y), p_->maps.index(),
                           p_->config.behaviour.suppress_radius_m);
  }
  p_->decision.follow(command, answered == TriggerKind::DistantFrontier);
}

Decision ReactiveBase::decide() {
  p_->triggers.apply_unanswered();
  // Candidates the gate did not answer by now are fused as VLFM would (fail-open).
  p_->gate.fail_open_pending();
  const DecisionMaker::Choice choice = p_->decision.choose();
  ControlMode mode = choice.mode;
  if (p_->triggers.deliberated() && mode != ControlMode::Stopped) mode = ControlMode::Deliberating;

  const std::vector<TriggerKind>& raised = p_->triggers.raised();
  Decision d;
  d.action = choice.action;
  d.stop_reason = choice.reason;
  d.counters = p_->counters;
  d.trace = StepTraceOut{p_->robot.step, p_->robot.pose,     p_->maps.index(), mode, choice.target.x(), choice.target.y(),
                         choice.action, !raised.empty(), raised.empty() ? TriggerKind::ContactStall : raised.front()};
  if (choice.action == ActionKind::Stop) {
    spdlog::info("step {}: STOP ({})", p_->robot.step,
                 choice.reason == StopReason::GoalReached ? "goal reached" : "no frontier");
  }
  return d;
}

}  // namespace fsnav::reactive_base
