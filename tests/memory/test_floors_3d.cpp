// Floor summaries from the 3-D map: each floor's explored volume between its plane and the
// plane above, and the stair openings the map saw through a floor's plane.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "memory/memory_fixtures.hpp"
#include "memory/rendered_views.hpp"

namespace fsnav::memory_store {
namespace {

constexpr double kStorey = 3.0;     // floor 1's plane
constexpr double kCameraUp = 0.88;  // the keyframes' camera above their floor
constexpr double kCeiling = 2.5;    // above the floor, as in the sim's buildings

// What a level camera kCameraUp above a floor sees, in its own frame (x forward): the floor,
// the ceiling, a wall `wall_m` ahead, and optionally a stairwell: a hole in the floor over x in
// [hole_x0, hole_x1), |y| < hole_half_width, walled at hole_x1 and floored `well_depth_m` below.
struct Scene {
  double wall_m = 4.0;
  double hole_x0 = 0, hole_x1 = 0, hole_half_width = 0, well_depth_m = 0;
};
constexpr Scene kStairwell{4.0, 2.0, 3.2, 0.6, 1.0};

// Planar depth (= distance along x for a level camera) per pixel, in the camera model of
// VoxelMap::insert; 0 where a ray meets nothing within 9 m.
std::vector<uint16_t> render(const Scene& scene) {
  static const testing::WallDepth camera;
  std::vector<uint16_t> depth(static_cast<size_t>(camera.width) * camera.height, 0);
  for (int v = 0; v < camera.height; ++v) {
    for (int u = 0; u < camera.width; ++u) {
      const double down = (v - camera.cy()) / camera.fx(), left = -(u - camera.cx()) / camera.fx();
      const double surface = down > 0 ? kCameraUp / down : down < 0 ? (kCeiling - kCameraUp) / -down : scene.wall_m;
      double x = std::min(surface, scene.wall_m);
      const bool over_hole = down > 0 && x >= scene.hole_x0 && x < scene.hole_x1 && std::abs(left * x) < scene.hole_half_width;
      if (over_hole) x = std::min((kCameraUp + scene.well_depth_m) / down, scene.hole_x1);  // its bottom or far wall
      if (x < 9.0) depth[static_cast<size_t>(v) * camera.width + u] = static_cast<uint16_t>(std::lround(x * 1000));
    }
  }
  return depth;
}

KeyframeRecord keyframe_seeing(KeyframeId id, int floor, double x, double y, double yaw, const Scene& scene) {
  static const testing::WallDepth camera;
  KeyframeRecord k = fixtures::keyframe(id, floor, x, y, yaw);
  k.z = floor * kStorey;
  k.depth = KeyframeDepth{camera.width, camera.height, camera.fx(), camera.fx(), camera.cx(), camera.cy(), kCameraUp, 0.0,
                          render(scene)};
  return k;
}

KeyframeRecord upstairs_keyframe(KeyframeId id) { return keyframe_seeing(id, 1, 0.0, 0.0, 0.0, kStairwell); }

KeyframeRecord downstairs_keyframe(KeyframeId id, double x, double y, double yaw) {
  return keyframe_seeing(id, 0, x, y, yaw, Scene{});
}

const FloorSummary& floor_of(const FloorSummaries& s, int floor) {
  const auto it = std::find_if(s.floors.begin(), s.floors.end(), [&](const FloorSummary& f) { return f.floor == floor; });
  static const FloorSummary missing;
  if (it != s.floors.end()) return *it;
  ADD_FAILURE() << "no summary of floor " << floor;
  return missing;
}

TEST(Floors3d, EachFloorHasItsOwnVolumeAndTheUpperOneItsStairOpening) {
  CoordinateMemory both(fixtures::small_config()), upstairs_only(fixtures::small_config());
  ASSERT_FALSE(both.add_keyframe(downstairs_keyframe(1, 0.0, 0.0, 0.0)));
  ASSERT_FALSE(both.add_keyframe(upstairs_keyframe(2)));
  ASSERT_FALSE(upstairs_only.add_keyframe(upstairs_keyframe(2)));

  const FloorSummaries s = both.floor_summaries(-1);
  ASSERT_EQ(s.floors.size(), 2u);
  const FloorSummary& ground = floor_of(s, 0);
  const FloorSummary& upper = floor_of(s, 1);
  EXPECT_DOUBLE_EQ(ground.plane_z, 0.0);
  EXPECT_DOUBLE_EQ(upper.plane_z, kStorey);
  EXPECT_GT(ground.explored_m3, 1.0);
  EXPECT_GT(upper.explored_m3, 1.0);
  EXPECT_DOUBLE_EQ(upper.explored_m3, floor_of(upstairs_only.floor_summaries(-1), 1).explored_m3)
      << "the ground floor's view adds nothing above floor 1's plane";
  const double total = both.map().known_volume_m3(-both.map().resolution_m(), 100.0);
  EXPECT_NEAR(ground.explored_m3 + upper.explored_m3, total, 1e-9) << "every known voxel on one floor";

  EXPECT_TRUE(ground.stair_openings.empty()) << "the ground floor is seen as floor, nothing through it";
  ASSERT_EQ(upper.stair_openings.size(), 1u);
  const StairOpening& o = upper.stair_openings[0];
  EXPECT_GT(o.x, kStairwell.hole_x0);
  EXPECT_LT(o.x, kStairwell.hole_x1);
  EXPECT_LT(std::abs(o.y), kStairwell.hole_half_width);
  EXPECT_GE(o.area_m2, both.config().map3d.min_stair_opening_m2);
}

TEST(Floors3d, ASingleFloorHasNoStairOpeningAndAnOpenTopBand) {
  CoordinateMemory memory(fixtures::small_config());
  ASSERT_FALSE(memory.add_keyframe(downstairs_keyframe(1, 0.0, 0.0, 0.0)));
  ASSERT_FALSE(memory.add_keyframe(downstairs_keyframe(2, 1.0, 1.0, M_PI / 2)));
  ASSERT_FALSE(memory.add_keyframe(downstairs_keyframe(3, -1.0, 0.5, M_PI)));
  const FloorSummaries s = memory.floor_summaries(0);
  ASSERT_EQ(s.floors.size(), 1u);
  EXPECT_TRUE(s.floors[0].stair_openings.empty());
  EXPECT_NEAR(s.floors[0].explored_m3, memory.map().known_volume_m3(-memory.map().resolution_m(), 100.0), 1e-9)
      << "everything from the floor's surface voxel up";
  EXPECT_GT(s.floors[0].explored_m3, 1.0);
}

TEST(Floors3d, AFloorWithoutKeyframesHasNoVolume) {
  CoordinateMemory memory(fixtures::small_config());
  const GridTransform g = fixtures::test_grid();
  ASSERT_FALSE(memory.add_observation(fixtures::observation(2, 0, fixtures::square(g, 0.0, 0.0, 1.0, 1.0))));
  const FloorSummaries s = memory.floor_summaries(2);
  ASSERT_EQ(s.floors.size(), 1u);
  EXPECT_DOUBLE_EQ(s.floors[0].explored_m3, 0.0);
  EXPECT_TRUE(s.floors[0].stair_openings.empty());
}

// The simulator's own 2-floor building (as bench_map3d): its stair leaves an opening in the
// upper floor that the renderer shows and the map must find, and nothing else.
TEST(Floors3d, TheSimulatorsStairwellIsTheUpperFloorsOnlyOpening) {
  sim_bridge::GeneratorParams params;
  params.name = "floors3d";
  params.seed = 7;
  params.floors = 2;
  const building::Building b = sim_bridge::generate_building(params);
  ASSERT_EQ(b.stairs.size(), 1u);
  std::vector<testing::RenderedView> views = testing::render_views(b, 80, 60, 150, 5);
  for (auto& v : testing::views_over_stair(b, b.stairs[0], 80, 60)) views.push_back(std::move(v));
  CoordinateMemory memory(fixtures::small_config());
  for (size_t i = 0; i < views.size(); ++i) {
    ASSERT_FALSE(memory.add_keyframe(testing::keyframe_of(views[i], static_cast<KeyframeId>(i + 1), true)));
  }
  const FloorSummaries s = memory.floor_summaries(-1);
  ASSERT_EQ(s.floors.size(), 2u);
  const FloorSummary& ground = floor_of(s, 0);
  const FloorSummary& upper = floor_of(s, 1);
  EXPECT_DOUBLE_EQ(upper.plane_z, b.floors[1].elevation_m);
  EXPECT_GT(ground.explored_m3, 10.0);
  EXPECT_GT(upper.explored_m3, 10.0);
  EXPECT_TRUE(ground.stair_openings.empty()) << ground.stair_openings.size() << " openings, the first at ("
                                             << ground.stair_openings.at(0).x << ", " << ground.stair_openings.at(0).y << ")";
  ASSERT_EQ(upper.stair_openings.size(), 1u);
  const StairOpening& o = upper.stair_openings[0];
  EXPECT_TRUE(b.stairs[0].contains(o.x, o.y)) << "(" << o.x << ", " << o.y << ") is not over the stair";
}

}  // namespace
}  // namespace fsnav::memory_store
