// Rendering, motion, stairs, geodesics and scoring against hand-computed cases.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>

#include "fsnav/sim_bridge/running_episode.hpp"
#include "fsnav/sim_bridge/motion.hpp"
#include "fsnav/sim_bridge/navigation.hpp"
#include "fsnav/sim_bridge/renderer.hpp"
#include "sim_fixtures.hpp"

using namespace fsnav::sim_bridge;
namespace building = fsnav::building;
using namespace fsnav::sim_bridge::testing;

namespace {

TEST(SimRender, DepthMatchesAnAnalyticRoomWithinOneCentimetre) {
  // 6 × 4 m room: inner wall faces at x = 0.05, 5.95 and y = 0.05, 3.95.
  const building::Building room = box_room(6.0, 4.0);
  CameraParams camera;  // 640×480, HFOV 79°
  Renderer renderer(room, camera);
  AgentState agent;
  agent.x = 3.0, agent.y = 2.0, agent.yaw = 0.0;
  const Frame frame = renderer.render(agent);
  const double fx = camera.fx();
  const int row = camera.height / 2;
  for (int i = 0; i < camera.width; ++i) {
    const double a = (i + 0.5 - camera.cx()) / fx;  // rightwards per unit forward (towards −y)
    const double front = 2.95, side = 1.95;
    const double expected = std::abs(a) * front <= side ? front : side / std::abs(a);
    ASSERT_NEAR(frame.depth_m[static_cast<size_t>(row) * camera.width + i], expected, 0.01) << "column " << i;
    ASSERT_EQ(frame.instance[static_cast<size_t>(row) * camera.width + i], kPixelWall);
  }
  // The bottom row sees the floor at planar depth h / v.
  const int bottom = camera.height - 1;
  const double v = (bottom + 0.5 - camera.cy()) / fx;
  EXPECT_NEAR(frame.depth_m[static_cast<size_t>(bottom) * camera.width + camera.width / 2], camera.height_m / v, 0.01);
  EXPECT_EQ(frame.instance[static_cast<size_t>(bottom) * camera.width + camera.width / 2], kPixelFloor);
  // Millimetre depth is the same number, and 0 outside [0.5, 5] m.
  EXPECT_EQ(frame.depth_mm[static_cast<size_t>(row) * camera.width + camera.width / 2], 2950);
}

TEST(SimRender, ObjectBoxesAreSeenAtTheirFaceAndHeight) {
  building::Building room = box_room(6.0, 4.0);
  room.objects.push_back({1, "tv_monitor", 0, 4.0, 1.5, 4.2, 2.5, 0.5, 1.2});
  building::derive_masks(room);
  CameraParams camera;
  camera.width = 320, camera.height = 240;
  Renderer renderer(room, camera);
  AgentState agent;
  agent.x = 2.0, agent.y = 2.0;
  const Frame frame = renderer.render(agent);
  const size_t centre = static_cast<size_t>(camera.height / 2) * camera.width + camera.width / 2;
  EXPECT_EQ(frame.instance[centre], 0);  // the box, at camera height 0.88 ∈ [0.5, 1.2]
  EXPECT_NEAR(frame.depth_m[centre], 2.0, 0.01);
  // Looking up 30° the centre ray passes over the box (z at 2 m is 0.88 + 2·tan 30° = 2.03).
  agent.tilt = 30.0 * M_PI / 180.0;
  EXPECT_NE(renderer.render(agent).instance[centre], 0);
}

TEST(SimMotion, ForwardTurnsAndTilt) {
  const building::Building room = box_room(4.0, 4.0, 3);
  Motion motion(room);
  AgentState a;
  ASSERT_TRUE(motion.place(a, 0, 1.0, 2.0, 0.0));
  auto out = motion.apply(a, Action::MoveForward);
  EXPECT_FALSE(out.collided);
  EXPECT_NEAR(a.x, 1.25, 1e-9);
  EXPECT_NEAR(a.path_length_m, 0.25, 1e-9);
  motion.apply(a, Action::TurnLeft);
  EXPECT_NEAR(a.yaw, M_PI / 6, 1e-9);
  motion.apply(a, Action::TurnRight);
  motion.apply(a, Action::TurnRight);
  EXPECT_NEAR(a.yaw, -M_PI / 6, 1e-9);
  motion.apply(a, Action::LookUp);
  motion.apply(a, Action::LookUp);  // clamped at +30°
  EXPECT_NEAR(a.tilt, M_PI / 6, 1e-9);
  for (int i = 0; i < 5; ++i) motion.apply(a, Action::LookDown);  // clamped at −60°
  EXPECT_NEAR(a.tilt, -M_PI / 3, 1e-9);
  EXPECT_EQ(a.collisions, 0u);
}

TEST(SimMotion, HeadOnCollisionCountsAndStaysNavigable) {
  const building::Building room = box_room(2.0, 2.0, 3);  // navigable x ∈ [0.2, 1.8)
  Motion motion(room);
  AgentState a;
  ASSERT_TRUE(motion.place(a, 0, 1.6, 1.0, 0.0));
  const auto out = motion.apply(a, Action::MoveForward);
  EXPECT_TRUE(out.collided);
  EXPECT_EQ(a.collisions, 1u);
  EXPECT_LT(a.x, 1.8);
  EXPECT_GT(a.x, 1.75);  // went as far as the boundary
  EXPECT_TRUE(motion.walkable(0, a.x, a.y));
  motion.apply(a, Action::MoveForward);
  EXPECT_EQ(a.collisions, 2u);
}

TEST(SimMotion, SlidesAlongAWallWhenHittingItObliquely) {
  const building::Building room = box_room(4.0, 2.0, 3);  // navigable y < 1.8
  Motion motion(room);
  AgentState a;
  ASSERT_TRUE(motion.place(a, 0, 1.0, 1.75, M_PI / 3));  // 60° towards the +y wall
  const double x0 = a.x;
  const auto out = motion.apply(a, Action::MoveForward);
  EXPECT_TRUE(out.collided);
  EXPECT_EQ(a.collisions, 1u);
  EXPECT_GT(a.x - x0, 0.1);  // the step continued along x
  EXPECT_TRUE(motion.walkable(0, a.x, a.y));
}

TEST(SimMotion, StairsChangeFloorAndHeight) {
  const building::Building b = two_floors();
  Motion motion(b);
  AgentState a;
  ASSERT_TRUE(motion.place(a, 0, 0.5, 1.0, 0.0));
  EXPECT_EQ(a.floor, 0);
  int floor_changes = 0;
  double last_z = a.z;
  for (int i = 0; i < 18; ++i) {
    floor_changes += motion.apply(a, Action::MoveForward).changed_floor;
    EXPECT_GE(a.z, last_z - 1e-9);
    last_z = a.z;
  }
  EXPECT_EQ(a.floor, 1);
  EXPECT_EQ(floor_changes, 1);
  EXPECT_NEAR(a.z, 3.0, 1e-9);
  // Half way up: z follows the ramp.
  AgentState mid;
  ASSERT_TRUE(motion.place(mid, 0, 2.0, 1.0, 0.0));
  EXPECT_NEAR(mid.z, 1.0, 1e-9);
  EXPECT_EQ(mid.floor, 0);
}

TEST(SimGeodesic, HandComputedDetourAroundAWall) {
  building::Building b = box_room(2.0, 1.0);  // navigable rows 1..18, cols 1..38
  for (int r = 0; r <= 16; ++r) b.floors[0].navigable.at(r, 10) = 0;
  const DistanceField field = geodesic_field(b, {{0, {5, 5}}});
  // (5,5) → (17,9): 4 diagonals + 8 straight; (17,9) → (17,11): 2; (17,11) → (5,15) as the first.
  const double cells = 2 * (4 * std::sqrt(2.0) + 8) + 2;
  EXPECT_NEAR(field.at(0, {5, 15}), cells * 0.05, 1e-4);
  EXPECT_NEAR(field.at(0, {10, 0 + 5}), 5 * 0.05, 1e-6);
  EXPECT_TRUE(std::isinf(field.at(0, {0, 0})));  // wall cell
}

TEST(SimGeodesic, CrossesFloorsThroughStairs) {
  const building::Building b = two_floors();
  const fsnav::Cell goal = b.floors[1].grid.world_to_cell(5.025, 1.025);
  const DistanceField field = geodesic_field(b, {{1, goal}});
  EXPECT_NEAR(field.at_world(0, 0.525, 1.025), 4.5, 1e-3);
}

EpisodeScore run_straight(int forward_steps) {
  const building::Building b = corridor_with_bed();
  CameraParams camera;
  camera.width = 64, camera.height = 48;
  Renderer renderer(b, camera);
  Perception perception{PerceptionParams{}};
  auto episode = Episode::start(b, renderer, perception, {"e", "bed", 0, 1.025, 0.625, 0.0, 500, 1});
  EXPECT_TRUE(episode) << (episode ? "" : episode.error());
  for (int i = 0; i < forward_steps; ++i) {
    (*episode)->observe();
    (*episode)->apply(Action::MoveForward);
  }
  (*episode)->observe();
  (*episode)->apply(Action::Stop, StopReason::GoalReached);
  EXPECT_TRUE((*episode)->finished());
  EXPECT_NEAR((*episode)->geodesic_m(), 3.0, 1e-4);
  return (*episode)->score();
}

TEST(SimScoring, OptimalPathHasSplOne) {
  const EpisodeScore s = run_straight(12);  // ends at x = 4.025, a view point 0.975 m from the bed
  EXPECT_TRUE(s.success);
  EXPECT_NEAR(s.spl, 1.0, 1e-6);
  EXPECT_EQ(s.steps, 13);
  EXPECT_NEAR(s.path_length_m, 3.0, 1e-9);
  EXPECT_EQ(s.failure, Failure::None);
  EXPECT_EQ(s.dts_m, 0.0);
}

TEST(SimScoring, StopTooFarButNearTheBedFailsAsNearMiss) {
  const EpisodeScore s = run_straight(11);  // x = 3.775: 1.225 m from the bed
  EXPECT_FALSE(s.success);
  EXPECT_EQ(s.spl, 0.0);
  EXPECT_EQ(s.failure, Failure::NearMiss);
  EXPECT_NEAR(s.goal_distance_m, 1.225, 1e-9);
  EXPECT_NEAR(s.dts_m, 0.25, 1e-4);  // to the view point at x = 4.025
}

TEST(SimScoring, StopFarFromTheBedFailsAsFalsePositive) {
  const EpisodeScore s = run_straight(4);  // x = 2.025: 2.975 m from the bed
  EXPECT_FALSE(s.success);
  EXPECT_EQ(s.failure, Failure::FalsePositive);
  EXPECT_NEAR(s.end_x, 2.025, 1e-9);
  EXPECT_NEAR(s.dts_m, 2.0, 1e-4);
}

TEST(SimScoring, FailureClassFromTerminationState) {
  EXPECT_EQ(classify_failure(true, true, StopReason::GoalReached, true, false), Failure::None);
  EXPECT_EQ(classify_failure(false, true, StopReason::GoalReached, false, false), Failure::FalsePositive);
  EXPECT_EQ(classify_failure(false, true, StopReason::NoFrontier, true, false), Failure::FalseNegative);
  EXPECT_EQ(classify_failure(false, true, StopReason::NoFrontier, false, false), Failure::NoFrontier);
  EXPECT_EQ(classify_failure(false, false, StopReason::None, true, false), Failure::FalseNegative);
  EXPECT_EQ(classify_failure(false, false, StopReason::None, false, false), Failure::StepOut);
  EXPECT_NEAR(spl(true, 3.0, 6.0), 0.5, 1e-12);
  EXPECT_EQ(spl(false, 3.0, 3.0), 0.0);
}

TEST(SimScoring, StartOffTheMaskIsRejectedWithAMessage) {
  const building::Building b = corridor_with_bed();
  Renderer renderer(b, CameraParams{});
  Perception perception{PerceptionParams{}};
  auto episode = Episode::start(b, renderer, perception, {"e7", "bed", 0, 5.5, 0.6, 0.0, 500, 1});
  ASSERT_FALSE(episode);
  EXPECT_NE(episode.error().find("episode e7: start (5.5"), std::string::npos) << episode.error();
  auto no_goal = Episode::start(b, renderer, perception, {"e8", "toilet", 0, 1.0, 0.6, 0.0, 500, 1});
  ASSERT_FALSE(no_goal);
  EXPECT_NE(no_goal.error().find("no instance of 'toilet'"), std::string::npos);
}

}  // namespace
