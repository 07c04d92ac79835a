// A seen stair's direction (FloorState::stairs): up by points above the floor, down by points
// below it, and no landmark while every point lies at the floor's level.
#include <gtest/gtest.h>

#include "fsnav/reactive_base/floor_state.hpp"
#include "shipped_config.hpp"

namespace fsnav::reactive_base {
namespace {

// One detection of `count` points in a row along +y from (x, y0), all at height z above the floor.
void add_row(FloorState& floor, double x, double y0, double z, int count = 8) {
  std::vector<Eigen::Vector3d> points;
  for (int k = 0; k < count; ++k) points.emplace_back(x, y0 + 0.1 * k, z);
  floor.stairs_seen.add_detection(points, 0.8f, Eigen::Vector2d(0, 0));
}

FloorState empty_floor(int index) { return FloorState(index, GridTransform{-10, -10, 0.05}, 400, testing::shipped_config()); }

// The foot of a flight up, seen first: most points on the floor's level, a few treads above.
// Their centroid lies near the floor, where the old rule read a stair down, and a run "down"
// at the foot of the stair up failed that stair for the rest of the episode (hm3d-like
// cross-floor runs chose floor -1 from floor 0 in 17 floor stalls of 200 episodes).
TEST(StairDirection, AFlightsFootWithAFewTreadsAboveLeadsUp) {
  FloorState floor = empty_floor(0);
  for (double x = 3.0; x < 3.5; x += 0.1) add_row(floor, x, 5.0, 0.02);
  add_row(floor, 3.6, 5.0, 0.35, 4);
  ASSERT_EQ(floor.stairs_seen.instances().size(), 1u);
  ASSERT_LT(floor.stairs_seen.instances()[0].centroid.z(), 0.2) << "the centroid is at the floor's level";
  const auto stairs = floor.stairs();
  ASSERT_EQ(stairs.size(), 1u);
  EXPECT_TRUE(stairs[0].leads_up);
  EXPECT_EQ(stairs[0].to_floor, 1);
}

TEST(StairDirection, AStairwellBelowTheFloorLeadsDown) {
  FloorState floor = empty_floor(1);
  for (double x = 3.0; x < 3.5; x += 0.1) add_row(floor, x, 5.0, -0.02);
  add_row(floor, 3.5, 5.0, -0.35, 4);
  ASSERT_EQ(floor.stairs_seen.instances().size(), 1u);
  const auto stairs = floor.stairs();
  ASSERT_EQ(stairs.size(), 1u);
  EXPECT_FALSE(stairs[0].leads_up);
  EXPECT_EQ(stairs[0].to_floor, 0);
  EXPECT_TRUE(stairs[0].seen_from) << "a stair down is approached by where it was seen from";
}

TEST(StairDirection, PointsOnlyAtTheFloorsLevelAreNoLandmarkYet) {
  FloorState floor = empty_floor(0);
  for (double x = 3.0; x < 3.5; x += 0.1) add_row(floor, x, 5.0, 0.1);
  ASSERT_EQ(floor.stairs_seen.instances().size(), 1u);
  EXPECT_TRUE(floor.stairs().empty()) << "neither up nor down is known";
  add_row(floor, 3.6, 5.0, 0.4, 4);
  ASSERT_EQ(floor.stairs_seen.instances().size(), 1u);
  EXPECT_EQ(floor.stairs().size(), 1u) << "treads seen above the floor: now it leads up";
}

// A stair down seen only by its top treads, the first one a riser (0.15-0.2 m) below the floor:
// it leads down. With 0.3 m it had no direction and was no landmark, so a robot upstairs knew one
// floor only and no floor stall could fire (mp3d-like cross-floor: mp3d-b00:94, mp3d-b02:132).
TEST(StairDirection, AStairDownSeenByItsTopTreadLeadsDown) {
  FloorState floor = empty_floor(1);
  for (double x = 3.0; x < 3.5; x += 0.1) add_row(floor, x, 5.0, -0.02);
  for (double x = 3.6; x < 3.95; x += 0.1) add_row(floor, x, 5.0, -0.17, 4);
  ASSERT_EQ(floor.stairs_seen.instances().size(), 1u);
  const auto stairs = floor.stairs();
  ASSERT_EQ(stairs.size(), 1u);
  EXPECT_FALSE(stairs[0].leads_up);
  EXPECT_EQ(stairs[0].to_floor, 0);
}

// A railing above a stairwell's treads: points on both sides of the floor, the bulk decides.
TEST(StairDirection, PointsAboveAndBelowAreDecidedByTheirBulk) {
  FloorState floor = empty_floor(1);
  for (double x = 3.0; x < 3.5; x += 0.1) add_row(floor, x, 5.0, -0.4);
  add_row(floor, 3.5, 5.0, -0.05, 3);
  add_row(floor, 3.5, 5.0, 0.31, 3);
  ASSERT_EQ(floor.stairs_seen.instances().size(), 1u);
  const auto stairs = floor.stairs();
  ASSERT_EQ(stairs.size(), 1u);
  EXPECT_FALSE(stairs[0].leads_up);
}

TEST(StairDirection, TheHeightIsValidatedAtStart) {
  const std::string error = testing::refusal_with("direction_min_height_m: 0.12", "direction_min_height_m: 0");
  EXPECT_NE(error.find("stairs.direction_min_height_m"), std::string::npos) << "accepted a height of 0: " << error;
}

}  // namespace
}  // namespace fsnav::reactive_base
