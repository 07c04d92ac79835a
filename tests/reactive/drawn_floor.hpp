#pragma once
// FloorMaps on drawn floors for the frontier-ranking tests (the stair search, searched rooms).
#include <algorithm>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "fsnav/reactive_base/floor_maps.hpp"
#include "fsnav/reactive_base/frontiers.hpp"
#include "shipped_config.hpp"
#include "synthetic_world.hpp"

namespace fsnav::reactive_base::testing {

// A corridor 2 m wide from x 0 to 6 m, open to the unknown at both ends, the robot at x 2: the
// west end's frontier is 2 m away, the east end's 4 m.
struct DrawnCorridor {
  ReactiveConfig config;
  RobotState robot;
  std::unique_ptr<FloorMaps> maps;

  explicit DrawnCorridor(const ReactiveConfig& with = shipped_config()) : config(with) {
    robot.pose = Pose3{2.0, 1.5, 0, 0};
    robot.have_pose = true;
    maps = std::make_unique<FloorMaps>(config, robot);
    maps->update_floor(ActionKind::TurnLeft);
    OccupancyMap& map = maps->here().occupancy;
    const GridTransform& t = map.transform();
    for (double x = 0.025; x < 6.0; x += 0.05)
      for (double y = 0.525; y < 2.5; y += 0.05) map.mark_free(t.world_to_cell(x, y));
    for (double x = -0.025; x < 6.05; x += 0.05) {
      map.mark_obstacle(t.world_to_cell(x, 0.475));
      map.mark_obstacle(t.world_to_cell(x, 2.525));
    }
  }

  // The corridor's cells within 1 m of x, each once, as a view `range_m` away shows them.
  std::vector<VisibleCell> cells_around(double x, float range_m = 1.0f) const {
    std::vector<VisibleCell> cells;
    const GridTransform& t = maps->here().values.transform();
    const Cell low = t.world_to_cell(x - 1.0, 0.525), high = t.world_to_cell(x + 1.0, 2.475);
    for (int row = low.row; row <= high.row; ++row)
      for (int col = low.col; col <= high.col; ++col) cells.push_back(VisibleCell{Cell{row, col}, range_m, 0.0f, true});
    return cells;
  }
  // Views of the cells within 1 m of x gave `value` to `layer`.
  void seen_around(ValueMap& layer, double x, float value) const { layer.integrate(cells_around(x), 1.5, value); }

  // The robot has been on the floor `steps` steps, and its exploration record holds them
  // (what update_frontiers adds each step).
  void been_on_the_floor_for(int steps) {
    maps->here().steps_here = steps;
    maps->here().explored_history.assign(static_cast<size_t>(steps), 10.0);
  }

  const Frontier& end(bool east) {
    maps->update_frontiers(0, TargetSuppression{});
    const auto& frontiers = maps->here().frontiers;
    EXPECT_EQ(frontiers.size(), 2u);
    return *std::find_if(frontiers.begin(), frontiers.end(),
                         [&](const Frontier& f) { return (f.waypoint.x() > 3.0) == east; });
  }
  uint32_t chosen() { return best_frontier(maps->here().frontiers, config.frontiers)->id; }
};

// One frame into a walled square room `size_m` on a side, from (1, 2) facing +x: the step's
// input with its rendered depth, and the floor maps to map it into.
struct OneView {
  ReactiveConfig config = shipped_config();
  RobotState robot;
  std::unique_ptr<FloorMaps> maps;
  SyntheticWorld world;
  std::vector<uint16_t> depth;
  StepInput input;

  explicit OneView(double size_m) : world(size_m) {
    robot.pose = Pose3{1.0, 2.0, 0, 0};
    robot.have_pose = true;
    maps = std::make_unique<FloorMaps>(config, robot);
    maps->update_floor(ActionKind::TurnLeft);
    input.pose = robot.pose;
    input.camera = test_camera();
    depth = world.render_depth(input.camera, robot.pose);
    input.depth_mm = depth;
  }
  Cell cell(double x, double y) const { return maps->here().values.transform().world_to_cell(x, y); }
};

}  // namespace fsnav::reactive_base::testing
