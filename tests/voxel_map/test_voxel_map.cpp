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

TEST(VoxelMap, ADepthOfZeroInsertsNothing) {
  const VoxelMap map = wall_map(0.0);  // no return at any pixel: too far, or too near, the camera cannot tell
  EXPECT_TRUE(map.occupied_voxels().empty());
  EXPECT_DOUBLE_EQ(map.known_volume_m3(-10.0, 10.0), 0.0) << "a zero is no information, not free space";
}

// The sim's renderer (and an RGB-D camera) writes 0 below its 0.5 m near limit too: keyframes
// taken 0.3 m from a wall see zeros there, and must neither free the wall nor the room behind it.
TEST(VoxelMap, ZerosCloseToAWallLeaveTheWallAndItsFarSideAlone) {
  VoxelMap map = wall_map();  // the wall at x = 2.05, seen once from 2 m
  const double known = map.known_volume_m3(-10.0, 10.0);
  const size_t occupied = map.occupied_voxels().size();
  static const testing::WallDepth wall;
  static const std::vector<uint16_t> zeros = wall.at(0.0);
  for (int k = 0; k < 3; ++k) map.insert(wall.view(Point3{1.75, 0, 1}, zeros));  // the robot stands at the wall
  EXPECT_DOUBLE_EQ(map.known_volume_m3(-10.0, 10.0), known) << "nothing became known behind the wall";
  EXPECT_EQ(map.occupied_voxels().size(), occupied) << "the wall's voxels stay occupied";
  EXPECT_FALSE(map.line_of_sight({1.75, 0, 1}, {3.5, 0, 0.8}, 0.3)) << "the wall still blocks the room behind it";
  EXPECT_FALSE(map.line_of_sight({0, 0, 1}, {3.5, 0, 0.5}, 0.3));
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
