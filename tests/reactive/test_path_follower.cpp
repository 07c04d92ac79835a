// PathFollower: the path to a point is kept between steps and planned again only when needed.
#include <gtest/gtest.h>

#include "fsnav/reactive_base/path_follower.hpp"

namespace fsnav::reactive_base {
namespace {

OccupancyMap free_map() {
  OccupancyMap map(GridTransform{0, 0, 0.05}, 80, 80, 0.0);
  for (int r = 0; r < 80; ++r) {
    for (int c = 0; c < 80; ++c) map.mark_free(Cell{r, c});
  }
  return map;
}

PlannerConfig planner_config() {
  PlannerConfig c;
  c.replan_interval = 10;
  return c;
}

TEST(PathFollower, FacesTheGoalThenMovesTowardIt) {
  const OccupancyMap map = free_map();
  RobotState robot;
  robot.step = 0;
  robot.pose = Pose3{0.5, 0.5, 0, M_PI / 2};  // facing +y, the goal is along +x
  PathFollower follower(planner_config(), robot);
  EXPECT_EQ(follower.go_to(map, Eigen::Vector2d(3.0, 0.5), 0.1), ActionKind::TurnRight);
  robot.pose.yaw = 0;
  EXPECT_EQ(follower.go_to(map, Eigen::Vector2d(3.0, 0.5), 0.1), ActionKind::MoveForward);
}

TEST(PathFollower, AnObstacleOnTheKeptPathMakesItPlanAround) {
  OccupancyMap map = free_map();
  RobotState robot;
  robot.step = 0;
  robot.pose = Pose3{0.5, 1.0, 0, 0};
  PathFollower follower(planner_config(), robot);
  const Eigen::Vector2d goal(3.5, 1.0);
  ASSERT_EQ(follower.go_to(map, goal, 0.1), ActionKind::MoveForward);
  // A wall across the straight path, with a gap far to the side: the kept path runs into it.
  for (int r = 0; r < 60; ++r) map.mark_obstacle(Cell{r, 40});
  robot.step = 1;
  const auto a = follower.go_to(map, goal, 0.1);
  ASSERT_TRUE(a);
  EXPECT_NE(*a, ActionKind::MoveForward) << "still heading straight into the new wall";
}

TEST(PathFollower, NoPathMeansNoAction) {
  OccupancyMap map = free_map();
  for (int r = 0; r < 80; ++r) map.mark_obstacle(Cell{r, 40});  // the map cut in two
  RobotState robot;
  robot.pose = Pose3{0.5, 1.0, 0, 0};
  PathFollower follower(planner_config(), robot);
  EXPECT_FALSE(follower.go_to(map, Eigen::Vector2d(3.5, 1.0), 0.1));
}

}  // namespace
}  // namespace fsnav::reactive_base
