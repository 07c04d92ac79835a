// fit_stair_axis: a seen stair's ramp, its rise and the line where it meets the floor; and a
// seen stair entered along that axis (FloorState::stairs).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "fsnav/reactive_base/floor_state.hpp"
#include "fsnav/reactive_base/stair_axis.hpp"
#include "shipped_config.hpp"

namespace fsnav::reactive_base {
namespace {

// Points on a 1 m wide ramp rising along -x from a foot at x = 4.6 (z = 0), slope 1, from
// x = `from` to x = `to`, every 0.1 m, with seeded noise in z; the sim's stairs are such ramps.
std::vector<Eigen::Vector3d> ramp_points(double from, double to, double noise_m, double z_offset = 0) {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, noise_m);
  std::vector<Eigen::Vector3d> out;
  for (double x = from; x >= to; x -= 0.1) {
    for (int k = 0; k < 9; ++k) out.emplace_back(x, 5.45 + 0.1 * k, (4.6 - x) + z_offset + noise(rng));
  }
  return out;
}

TEST(StairAxis, ARampGivesItsRiseAndItsFoot) {
  const auto axis = fit_stair_axis(ramp_points(4.5, 3.2, 0.05), StairAxisLimits{});
  ASSERT_TRUE(axis);
  EXPECT_NEAR(axis->rise.x(), -1.0, 0.02) << "it rises toward -x";
  EXPECT_NEAR(axis->slope, 1.0, 0.05);
  EXPECT_NEAR(axis->edge.x(), 4.6, 0.1) << "its foot, where z = 0";
  EXPECT_NEAR(axis->edge.y(), 5.85, 0.05) << "on the line through the points' middle";
}

TEST(StairAxis, TheHeadOfAStairDownIsWhereItMeetsTheFloor) {
  // The same ramp 3 m lower: its points lie below the floor, and z = 0 is its head at x = 1.6.
  const auto axis = fit_stair_axis(ramp_points(2.5, 1.9, 0.02, -3.0), StairAxisLimits{});
  ASSERT_TRUE(axis);
  EXPECT_NEAR(axis->edge.x(), 1.6, 0.1);
  EXPECT_NEAR(axis->rise.x(), -1.0, 0.02);
}

TEST(StairAxis, PointsThatAreNoRampGiveNoAxis) {
  const StairAxisLimits limits;
  EXPECT_FALSE(fit_stair_axis(ramp_points(4.5, 4.2, 0.0), limits)) << "too few points";
  std::vector<Eigen::Vector3d> flat, wall, line;
  for (double x = 0; x < 1; x += 0.1)
    for (double y = 0; y < 1; y += 0.1) flat.emplace_back(x, y, 0.05 * x);
  EXPECT_FALSE(fit_stair_axis(flat, limits)) << "a landing: no rise";
  // A wall of the stairwell: z spread over the same few x, y, not a function of them.
  for (double y = 0; y < 1; y += 0.1)
    for (double z = -2.5; z < 0; z += 0.25) wall.emplace_back(0.02 * z, y, z);
  EXPECT_FALSE(fit_stair_axis(wall, limits)) << "a wall is far steeper than a stair";
  for (double x = 0; x < 2; x += 0.1) line.emplace_back(x, 0, x);
  EXPECT_FALSE(fit_stair_axis(line, limits)) << "points on one line leave the tilt across it open";
  auto rough = ramp_points(4.5, 3.2, 0.6);
  EXPECT_FALSE(fit_stair_axis(rough, limits)) << "far from any plane";
  EXPECT_FALSE(fit_stair_axis(ramp_points(2.5, 1.9, 0.02, -4.0), limits))
      << "a lower flight seen through the opening, 2 m and more below the floor: its head is not near any point";
}

// A seen stair is entered at its foot, from level floor, heading up its axis; one whose points
// give no axis keeps its points' centroid and no heading.
TEST(StairAxis, ASeenStairIsEnteredAlongItsAxis) {
  const ReactiveConfig& config = testing::shipped_config();
  FloorState floor(0, GridTransform{-10, -10, 0.05}, 400, config);
  // One detection per row of the ramp: a detection keeps at most 16 of its points, and the base
  // fuses a stair over many frames.
  const auto points = ramp_points(4.5, 3.2, 0.02);
  for (size_t row = 0; row + 9 <= points.size(); row += 9) {
    floor.stairs_seen.add_detection({points.begin() + row, points.begin() + row + 9}, 0.9f, Eigen::Vector2d(2.0, 7.0));
  }
  const auto stairs = floor.stairs();
  ASSERT_EQ(stairs.size(), 1u);
  EXPECT_TRUE(stairs[0].leads_up);
  ASSERT_TRUE(stairs[0].heading);
  EXPECT_NEAR(std::abs(*stairs[0].heading), M_PI, 0.05) << "up the ramp, toward -x";
  EXPECT_NEAR(stairs[0].position.x(), 4.6 + config.stairs.foot_clearance_m, 0.12) << "short of its foot";
  EXPECT_NEAR(stairs[0].position.y(), 5.85, 0.1);

  FloorState other(0, GridTransform{-10, -10, 0.05}, 400, config);
  std::vector<Eigen::Vector3d> blob;
  for (double x = 0; x < 0.5; x += 0.1)
    for (double y = 0; y < 0.5; y += 0.1) blob.emplace_back(3 + x, 3 + y, 0.6);
  other.stairs_seen.add_detection(blob, 0.9f);
  const auto seen = other.stairs();
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_FALSE(seen[0].heading) << "no ramp in its points";
  EXPECT_NEAR(seen[0].position.x(), 3.2, 0.1) << "its points' centroid";
}

TEST(StairAxis, TheAxisLimitsAreValidatedAtStart) {
  const std::string error = testing::refusal_with("axis_max_residual_m: 0.25", "axis_max_residual_m: 0");
  EXPECT_NE(error.find("stairs.axis_max_residual_m"), std::string::npos) << "accepted a residual of 0: " << error;
}

}  // namespace
}  // namespace fsnav::reactive_base
