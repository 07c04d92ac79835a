// PathFollower: the kept A* path to a point, and the step's action along it.
#include "fsnav/reactive_base/path_follower.hpp"

#include <algorithm>
#include <cmath>

namespace fsnav::reactive_base {

bool PathFollower::needs_replan(const OccupancyMap& map, const Eigen::Vector2d& goal, double goal_tolerance_m) const {
  if (!path_ || (path_goal_ - goal).norm() > goal_tolerance_m || robot_.step - path_step_ >= config_.replan_interval) {
    return true;
  }
  return std::any_of(path_->cells.begin(), path_->cells.end(),
                     [&](const Cell& c) { return map.state(c) == CellState::Obstacle; });
}

std::optional<ActionKind> PathFollower::go_to(const OccupancyMap& map, const Eigen::Vector2d& goal, double radius_m,
                                              double goal_tolerance_m) {
  const Pose3& pose = robot_.pose;
  if (needs_replan(map, goal, goal_tolerance_m)) {
    path_ = planner_.plan(map, robot_.position(), goal, radius_m);
    path_goal_ = goal;
    path_step_ = robot_.step;
  }
  if (!path_) return std::nullopt;
  if (path_->points.size() < 2) {
    const Eigen::Vector2d d = goal - robot_.position();
    return face(pose.yaw, std::atan2(d.y(), d.x()), config_.turn_threshold_rad);
  }
  return follow_path(*path_, map, pose.x, pose.y, pose.yaw, config_);
}

}  // namespace fsnav::reactive_base
