#pragma once
// A* over the occupancy grid (8-connected, octile costs). Obstacles are impassable; the
// agent-radius band and unknown cells cost extra, so paths keep clear of walls but a robot
// that slid into the band can still leave it. The goal is any cell within a radius.
#include <Eigen/Core>

#include <optional>
#include <utility>
#include <vector>

#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/occupancy_map.hpp"

namespace fsnav::reactive_base {

struct Path {
  std::vector<Cell> cells;           // start ... goal
  std::vector<Eigen::Vector2d> points;
  double cost = 0;
  double length_m = 0;
};

class Planner {
 public:
  explicit Planner(const PlannerConfig& config) : config_(config) {}
  // nullopt when no cell within `goal_radius_m` of the goal is reachable.
  std::optional<Path> plan(const OccupancyMap& map, const Eigen::Vector2d& start, const Eigen::Vector2d& goal,
                           double goal_radius_m);

 private:
  PlannerConfig config_;
  // Reused between calls: the search window's costs and parents.
  std::vector<float> cost_;
  std::vector<int> parent_;
  std::vector<uint8_t> closed_;
  // The open list, a binary heap of (f, local index) kept by std::push_heap and std::pop_heap
  // with std::greater's order, as std::priority_queue would, but with its storage reused.
  std::vector<std::pair<double, int>> open_;
};

// Turns a path into one discrete action: turn toward the lookahead point when the heading
// error exceeds the threshold, otherwise move forward. The lookahead point is the farthest
// path point within `lookahead_max_m` that a straight line from the robot reaches through no
// obstacle and no more inflated cells than the path itself crosses on the way (the path
// pulled straight), and at least the first point `lookahead_m` away; both counted from the
// point the robot has got to along the path, which it keeps for up to replan_interval steps.
ActionKind follow_path(const Path& path, const OccupancyMap& map, double x, double y, double yaw,
                       const PlannerConfig& config);
// The turn (or forward) that faces `heading_rad` from `yaw`.
ActionKind face(double yaw, double heading_rad, double threshold_rad);

}  // namespace fsnav::reactive_base
