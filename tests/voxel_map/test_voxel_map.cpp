// VoxelMap: ray-cast insertion of a depth view, the line-of-sight test (occupied voxels block,
// free and unknown do not, the target's own surface does not), volumes and .bt round trips.
#include <gtest/gtest.h>

#include "fsnav/voxel_map/voxel_map.hpp"
#include "voxel_map/wall_view.hpp"

namespace fsnav::voxel_map {
namespace {

// The camera at (0, 0, 1) facing +x, seeing a wall 2.05 m ahead (inside the voxels of x in [2.0, 2.1)).
VoxelMap wall_map(double wall_m = 2.05) {
  static const testing::WallDepth wall;
  static std::vector<uint16_t> depth;
  depth = wall.at(wall_m);
  VoxelMap map(MapSettings{0.1, 5.0});
  map.insert(wall.view(Point3{0, 0, 1}, depth));
  return map;
}

TEST(VoxelMap, AWallBlocksTheRayToAPointBeyondIt) {
  const VoxelMap map = wall_map();
  EXPECT_FALSE(map.line_of_sight({0, 0, 1}, {3.5, 0, 0.5}, 0.3)) << "the wall at x = 2.05 stands in between";
  EXPECT_TRUE(map.line_of_sight({0, 0, 1}, {1.5, 0.2, 0.5}, 0.3)) << "in front of the wall: free space";
  // A target 0.15 m into the wall (OctoMap measures the range to voxel centres): its own surface.
  EXPECT_TRUE(map.line_of_sight({0, 0, 1}, {2.2, 0, 1.0}, 0.3)) << "the wall within the tolerance is the target's surface";
  EXPECT_FALSE(map.line_of_sight({0, 0, 1}, {2.2, 0, 1.0}, 0.0)) << "without the tolerance the surface blocks";
}

TEST(VoxelMap, UnknownSpaceDoesNotBlock) {
  const VoxelMap empty(MapSettings{0.1, 5.0});
  EXPECT_TRUE(empty.line_of_sight({0, 0, 1}, {4, 3, 0.5}, 0.3));
  const VoxelMap map = wall_map();
  EXPECT_TRUE(map.line_of_sight({0, 0, 1}, {0, 4, 1}, 0.3)) << "sideways, never seen";
}

TEST(VoxelMap, NoReturnMarksFreeSpaceOnly) {
  const VoxelMap map = wall_map(0.0);  // nothing within range
  EXPECT_TRUE(map.occupied_voxels().empty());
  EXPECT_GT(map.known_volume_m3(0.0, 2.0), 1.0) << "the view cone up to 5 m is free";
}

TEST(VoxelMap, KnownVolumeCountsTheHeightBand) {
  const VoxelMap map = wall_map();
  EXPECT_GT(map.known_volume_m3(0.0, 2.0), 0.5);
  EXPECT_DOUBLE_EQ(map.known_volume_m3(10.0, 12.0), 0.0) << "nothing seen 10 m up";
  EXPECT_FALSE(map.occupied_voxels().empty());
}

TEST(VoxelMap, ABtFileRoundTrips) {
  const VoxelMap map = wall_map();
  const std::string bt = map.to_bt();
  EXPECT_EQ(bt.rfind("# Octomap OcTree binary file", 0), 0u);
  auto loaded = VoxelMap::from_bt(bt);
  ASSERT_TRUE(loaded) << loaded.error();
  EXPECT_DOUBLE_EQ(loaded->resolution_m(), 0.1);
  EXPECT_EQ(loaded->occupied_voxels().size(), map.occupied_voxels().size());
  EXPECT_FALSE(loaded->line_of_sight({0, 0, 1}, {3.5, 0, 0.5}, 0.3));
  EXPECT_TRUE(VoxelMap::from_bt(VoxelMap(MapSettings{}).to_bt())) << "an empty map is a file too";
}

TEST(VoxelMap, ACorruptBtIsRefusedWithItsReason) {
  std::string bt = wall_map().to_bt();
  bt.resize(bt.size() - 7);
  auto truncated = VoxelMap::from_bt(bt);
  ASSERT_FALSE(truncated);
  EXPECT_NE(truncated.error().find("truncated"), std::string::npos) << truncated.error();
  auto other = VoxelMap::from_bt("P6\n1 1\n255\nabc");
  ASSERT_FALSE(other);
  EXPECT_NE(other.error().find("not an OctoMap binary file"), std::string::npos) << other.error();
}

}  // namespace
}  // namespace fsnav::voxel_map
