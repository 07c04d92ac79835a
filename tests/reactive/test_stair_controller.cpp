// StairController: the floor the base chooses on a floor stall, the stair run toward a floor,
// and a failed stair failed on its own floor.
#include <gtest/gtest.h>

#include <set>

#include "fsnav/reactive_base/stair_controller.hpp"
#include "shipped_config.hpp"

namespace fsnav::reactive_base {
namespace {

// The robot on floor 0 at the origin, with passages (level point, heading) to the floors given.
struct Floors {
  RobotState robot;
  FloorMaps maps{testing::shipped_config(), robot};
  PathFollower path{testing::shipped_config().planner, robot};
  StairController stairs{testing::shipped_config(), robot, maps, path};

  explicit Floors(const std::vector<std::pair<Eigen::Vector2d, int>>& passages) {
    robot.step = 0;
    robot.pose = Pose3{0, 0, 0, 0};
    robot.have_pose = true;
    maps.update_floor(ActionKind::TurnLeft);
    for (const auto& [at, to] : passages) {
      maps.here().passages.push_back(StairLandmark{at, to > 0, false, to, 0.0, std::nullopt});
    }
  }
};

TEST(StairController, AFloorStallTakesTheNearestStairToAFloorNotVisited) {
  Floors f({{Eigen::Vector2d(4, 0), 1}, {Eigen::Vector2d(2, 0), -1}});
  EXPECT_EQ(f.stairs.base_floor_choice(), -1) << "both unvisited: the nearer stair";
  ASSERT_TRUE(f.stairs.start(1));
  EXPECT_TRUE(f.stairs.active());
  EXPECT_FALSE(f.stairs.climbing()) << "a run starts with the approach";
  EXPECT_EQ(f.stairs.base_floor_choice(), std::nullopt) << "no floor choice while on a run";
}

// A floor the robot climbed to that stalls by its gain keeps the robot while one of its
// frontiers still shows a cue: the floor below was left for showing none. Without a cue left,
// or with nothing left to explore, the base goes back down (hm3d-like cross-floor: 43 of 79
// robots that reached the goal's floor before step 400 went back down from it and failed).
TEST(StairController, AFloorWithACueLeftIsNotLeftForAFloorLeftWithout) {
  Floors f({{Eigen::Vector2d(4, 0), 1}});
  f.maps.here().last_stall = FloorStallCause::NoValue;  // floor 0: left for lack of a cue
  f.robot.step = 200;
  f.robot.pose = Pose3{4, 0, 3.0, 0};
  EXPECT_FALSE(f.maps.update_floor(ActionKind::MoveForward)) << "on the stair";
  f.robot.pose = Pose3{4.25, 0, 3.0, 0};
  ASSERT_TRUE(f.maps.update_floor(ActionKind::MoveForward)) << "level at the top";
  ASSERT_EQ(f.maps.index(), 1);
  FloorState& upstairs = f.maps.here();
  ASSERT_FALSE(upstairs.passages.empty()) << "the stair it came by leads back";
  const double no_cue = testing::shipped_config().triggers.floor_stall_value_below;
  ASSERT_GT(no_cue, 0) << "the value rule is on as shipped";
  Frontier cue, dull;
  cue.value = no_cue + 0.2;
  dull.value = no_cue - 0.05;
  upstairs.frontiers = {dull, cue};
  upstairs.last_stall = FloorStallCause::NoGain;
  upstairs.stalls_here = 2;
  EXPECT_EQ(f.stairs.base_floor_choice(), std::nullopt) << "a cue is left here: stay";
  upstairs.frontiers = {dull};
  EXPECT_EQ(f.stairs.base_floor_choice(), 0) << "no cue here either: back to the floor with area left";
  upstairs.stalls_here = 1;
  EXPECT_EQ(f.stairs.base_floor_choice(), std::nullopt) << "its first stall: a window of the stair search first";
  upstairs.stalls_here = 2;
  upstairs.frontiers.clear();
  upstairs.last_stall = FloorStallCause::NoFrontier;
  EXPECT_EQ(f.stairs.base_floor_choice(), 0) << "nothing left here";
  upstairs.frontiers = {cue};
  upstairs.last_stall = FloorStallCause::NoValue;
  EXPECT_EQ(f.stairs.base_floor_choice(), std::nullopt) << "left for lack of a cue: trading places";
}

// The floors the slow layer's floor decision is offered are the ones this rule would take a
// stair toward: the floor it came from only when this floor may be left for it. Offering it
// always let the model send the robot back from the goal's floor (hm3d-like cross-floor, full:
// all 28 floor commands given on the goal's floor went to a floor already visited).
TEST(StairController, OpenFloorsAreTheFloorsItsRuleWouldTake) {
  Floors f({{Eigen::Vector2d(4, 0), 1}});
  EXPECT_EQ(f.stairs.open_floors(), std::set<int>{1}) << "not visited yet";
  f.maps.here().last_stall = FloorStallCause::NoValue;
  f.robot.step = 200;
  f.robot.pose = Pose3{4, 0, 3.0, 0};
  EXPECT_FALSE(f.maps.update_floor(ActionKind::MoveForward));
  f.robot.pose = Pose3{4.25, 0, 3.0, 0};
  ASSERT_TRUE(f.maps.update_floor(ActionKind::MoveForward));
  FloorState& upstairs = f.maps.here();
  const double no_cue = testing::shipped_config().triggers.floor_stall_value_below;
  Frontier cue, dull;
  cue.value = no_cue + 0.2;
  dull.value = no_cue - 0.05;
  upstairs.frontiers = {dull, cue};
  upstairs.last_stall = FloorStallCause::NoGain;
  upstairs.stalls_here = 2;
  EXPECT_TRUE(f.stairs.open_floors().empty()) << "a cue is left here: the floor below is no choice";
  upstairs.frontiers = {dull};
  EXPECT_EQ(f.stairs.open_floors(), std::set<int>{0});
  upstairs.stalls_here = 1;
  EXPECT_TRUE(f.stairs.open_floors().empty()) << "its first stall: the stair search's window first";
  upstairs.stalls_here = 2;
  upstairs.frontiers.clear();
  upstairs.last_stall = FloorStallCause::NoFrontier;
  EXPECT_EQ(f.stairs.open_floors(), std::set<int>{0});
  ASSERT_TRUE(f.stairs.start(0));
  EXPECT_TRUE(f.stairs.open_floors().empty()) << "on a run";
}

TEST(StairController, AStairToNoWantedFloorIsNotTaken) {
  Floors f({{Eigen::Vector2d(4, 0), 1}});
  EXPECT_FALSE(f.stairs.start(-1)) << "the only stair leads up";
  EXPECT_FALSE(f.stairs.active());
}

TEST(StairController, ARunOutOfTimeFailsItsStairOnThisFloor) {
  Floors f({{Eigen::Vector2d(4, 0), 1}});
  ASSERT_TRUE(f.stairs.start(std::nullopt));
  Eigen::Vector2d target;
  EXPECT_TRUE(f.stairs.act(target)) << "approaching";
  EXPECT_EQ(target, Eigen::Vector2d(4, 0));
  f.robot.step = testing::shipped_config().stairs.approach_max_steps + 1;
  EXPECT_FALSE(f.stairs.act(target)) << "the approach took too long";
  f.stairs.fail();
  EXPECT_FALSE(f.stairs.active());
  EXPECT_EQ(f.stairs.base_floor_choice(), std::nullopt) << "the failed stair is not chosen again";
  EXPECT_FALSE(f.stairs.start(std::nullopt));
}

TEST(StairController, AtThePassageItClimbsAlongThePassagesHeading) {
  Floors f({{Eigen::Vector2d(0.1, 0), 1}});
  ASSERT_TRUE(f.stairs.start(1));
  Eigen::Vector2d target;
  EXPECT_EQ(f.stairs.act(target), ActionKind::MoveForward) << "within a step of the level point, heading 0";
  EXPECT_TRUE(f.stairs.climbing());
}

// A climb whose heading pushes it into the stair's railing slides along the ramp; the slide and
// the z it gained tell the way up. Aimed from beside a stair's points at their centroid, a climb
// pushed into the railing for its 40 steps and failed the stair (hm3d-like cross-floor `full`,
// session 15: 23 runs that did not change the floor, 10 robots that never left the start floor).
struct Climb : Floors {
  Eigen::Vector2d target;
  explicit Climb(int to_floor) : Floors({{Eigen::Vector2d(0.1, 0), to_floor}}) {
    EXPECT_TRUE(stairs.start(to_floor));
    EXPECT_EQ(stairs.act(target), ActionKind::MoveForward) << "the climb starts heading 0";
    EXPECT_TRUE(stairs.climbing());
  }
  // The forward move moved the robot by (dx, dy) and dz; the climb's next action.
  std::optional<ActionKind> after_move(double dx, double dy, double dz) {
    robot.step += 1;
    robot.pose.x += dx, robot.pose.y += dy, robot.pose.z += dz;
    return stairs.act(target);
  }
};

TEST(StairController, ABlockedClimbTurnsAlongTheSlopeItSlidOn) {
  Climb up(1);
  EXPECT_EQ(up.after_move(0, 0.01, 0.01), ActionKind::TurnLeft) << "slid north and rose: north is up";

  Climb up_the_other_way(1);
  EXPECT_EQ(up_the_other_way.after_move(0, 0.01, -0.01), ActionKind::TurnRight) << "slid north and sank: up is south";

  Climb down(-1);
  EXPECT_EQ(down.after_move(0, 0.01, 0.01), ActionKind::TurnRight) << "going down: away from the rise";
}

TEST(StairController, AClimbKeepsItsHeadingUnlessAMoveSlidOnASlope) {
  Climb through(1);
  EXPECT_EQ(through.after_move(0.25, 0.01, 0.1), ActionKind::MoveForward) << "the move went through";
  Climb level(1);
  EXPECT_EQ(level.after_move(0, 0.01, 0.0), ActionKind::MoveForward) << "slid on level floor: a wall, not the ramp";
  Climb dead(1);
  EXPECT_EQ(dead.after_move(0, 0.001, 0.001), ActionKind::MoveForward) << "stopped dead: nothing felt";
}

}  // namespace
}  // namespace fsnav::reactive_base
