#include <gtest/gtest.h>

#include "fsnav/reactive_base/planner.hpp"

namespace fsnav::reactive_base {
namespace {

OccupancyMap free_map(double agent_radius = 0.0) {
  OccupancyMap map(GridTransform{0, 0, 0.05}, 60, 60, agent_radius);
  for (int r = 0; r < 60; ++r) {
    for (int c = 0; c < 60; ++c) map.mark_free(Cell{r, c});
  }
  return map;
}

Eigen::Vector2d centre(const OccupancyMap& map, int r, int c) { return map.transform().cell_center(Cell{r, c}); }

TEST(Planner, StraightLineInOpenSpace) {
  const OccupancyMap map = free_map();
  Planner planner(PlannerConfig{});
  const auto path = planner.plan(map, centre(map, 10, 10), centre(map, 10, 30), 0.0);
  ASSERT_TRUE(path);
  EXPECT_NEAR(path->cost, 20.0, 1e-4);
  EXPECT_EQ(path->cells.size(), 21u);
  EXPECT_NEAR(path->length_m, 1.0, 1e-9);
}

TEST(Planner, KnownShortestPathAroundAWall) {
  OccupancyMap map = free_map();
  for (int r = 0; r <= 15; ++r) map.mark_obstacle(Cell{r, 20});
  Planner planner(PlannerConfig{});
  const auto path = planner.plan(map, centre(map, 10, 10), centre(map, 10, 30), 0.0);
  ASSERT_TRUE(path);
  // Two octile legs through the gap cell (16, 20): 2 × (10 + (√2 − 1)·6).
  EXPECT_NEAR(path->cost, 2 * (10 + (M_SQRT2 - 1) * 6), 1e-3);
  for (const Cell& c : path->cells) EXPECT_NE(map.state(c), CellState::Obstacle);
  EXPECT_EQ(path->cells.back(), (Cell{10, 30}));
}

TEST(Planner, InflationBandCostsExtraAndGoalRadiusEndsEarly) {
  OccupancyMap map = free_map(0.18);
  for (int c = 0; c < 60; ++c) map.mark_obstacle(Cell{12, c});  // wall 2 cells beside the straight line
  PlannerConfig config;
  config.inflated_cost = 8;
  Planner planner(config);
  const auto path = planner.plan(map, centre(map, 20, 10), centre(map, 20, 30), 0.5);
  ASSERT_TRUE(path);
  EXPECT_NEAR(path->cost, 10.0, 1e-4);  // stops 10 cells (0.5 m) short of the goal
  const auto blocked = planner.plan(map, centre(map, 20, 10), centre(map, 5, 10), 0.0);
  EXPECT_FALSE(blocked.has_value());    // beyond a full wall
}

TEST(Follower, TurnsTowardThePathThenMovesForward) {
  const OccupancyMap map = free_map();
  Planner planner(PlannerConfig{});
  const auto path = planner.plan(map, centre(map, 10, 10), centre(map, 40, 10), 0.0);  // due north (+y)
  ASSERT_TRUE(path);
  const Eigen::Vector2d s = centre(map, 10, 10);
  EXPECT_EQ(follow_path(*path, map, s.x(), s.y(), 0.0, PlannerConfig{}), ActionKind::TurnLeft);
  EXPECT_EQ(follow_path(*path, map, s.x(), s.y(), M_PI, PlannerConfig{}), ActionKind::TurnRight);
  EXPECT_EQ(follow_path(*path, map, s.x(), s.y(), M_PI / 2 + 0.2, PlannerConfig{}), ActionKind::MoveForward);
}

// An 8-connected path to a goal 8° off an axis starts with diagonals. Facing a little right
// of the goal, the robot moves on: it aims at the path pulled straight (within 10° of the
// goal), not at the point half a metre along it (22° off, past the turn threshold).
TEST(Follower, AimsAtThePathPulledStraight) {
  const OccupancyMap map = free_map();
  Planner planner(PlannerConfig{});
  const Eigen::Vector2d s = centre(map, 10, 10), g = centre(map, 15, 45);
  const auto path = planner.plan(map, s, g, 0.0);
  ASSERT_TRUE(path);
  const double yaw = std::atan2(g.y() - s.y(), g.x() - s.x()) - 0.15;
  EXPECT_EQ(follow_path(*path, map, s.x(), s.y(), yaw, PlannerConfig{}), ActionKind::MoveForward);
  PlannerConfig unpulled;
  unpulled.lookahead_max_m = unpulled.lookahead_m;
  EXPECT_EQ(follow_path(*path, map, s.x(), s.y(), yaw, unpulled), ActionKind::TurnLeft);
}

// The straight line never cuts a wall's corner the path goes round.
TEST(Follower, NeverAimsThroughAWall) {
  OccupancyMap map = free_map();
  for (int r = 0; r <= 15; ++r) map.mark_obstacle(Cell{r, 20});
  Planner planner(PlannerConfig{});
  const Eigen::Vector2d s = centre(map, 10, 10), g = centre(map, 10, 30);
  const auto path = planner.plan(map, s, g, 0.0);
  ASSERT_TRUE(path);
  EXPECT_EQ(follow_path(*path, map, s.x(), s.y(), 0.0, PlannerConfig{}), ActionKind::TurnLeft)
      << "facing the goal through the wall, it turns toward the gap";
}

}  // namespace
}  // namespace fsnav::reactive_base
