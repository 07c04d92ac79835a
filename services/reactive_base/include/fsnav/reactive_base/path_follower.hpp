#pragma once
// Goes to a point: keeps the A* path to it and turns it into one action per step. The path is
// kept between steps and planned again only when the goal moved, every `replan_interval`
// steps, or when it runs into a new obstacle; whoever changes the map or the goal under it
// calls reset().
#include <Eigen/Core>

#include <optional>

#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/planner.hpp"
#include "fsnav/reactive_base/robot_state.hpp"

namespace fsnav::reactive_base {

class PathFollower {
 public:
  PathFollower(const PlannerConfig& config, const RobotState& robot) : config_(config), robot_(robot), planner_(config) {}

  // The action toward `goal` (reached within `radius_m`) on `map`; none when no path reaches it.
  // A goal that moved by at most `goal_tolerance_m` keeps the path.
  std::optional<ActionKind> go_to(const OccupancyMap& map, const Eigen::Vector2d& goal, double radius_m,
                                  double goal_tolerance_m = 0.1);
  void reset() { path_.reset(); }

 private:
  bool needs_replan(const OccupancyMap& map, const Eigen::Vector2d& goal, double goal_tolerance_m) const;

  PlannerConfig config_;
  const RobotState& robot_;
  Planner planner_;
  std::optional<Path> path_;
  Eigen::Vector2d path_goal_ = Eigen::Vector2d::Zero();
  long path_step_ = -1000;
};

}  // namespace fsnav::reactive_base
