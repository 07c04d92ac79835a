#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fsnav/reactive_base/floor_maps.hpp"
#include "fsnav/reactive_base/grid.hpp"
#include "fsnav/reactive_base/occupancy_map.hpp"
#include "fsnav/reactive_base/travel_distance.hpp"
#include "shipped_config.hpp"

namespace fsnav::reactive_base {
namespace {

// A 5 m x 5 m map at 5 cm, all free, with walls drawn in.
struct Room {
  OccupancyMap map{GridTransform{0, 0, 0.05}, 100, 100, 0.18};
  Room() {
    for (int r = 0; r < 100; ++r)
      for (int c = 0; c < 100; ++c) map.mark_free(Cell{r, c});
  }
  void wall_at_column(int col, int row_from, int row_to) {
    for (int r = row_from; r <= row_to; ++r) map.mark_obstacle(Cell{r, col});
  }
  CellBounds everything() const { return CellBounds{0, 99, 0, 99}; }
};

TEST(TravelDistances, OverOpenFloorTheyAreTheStraightLine) {
  Room room;
  TravelDistances d;
  d.compute(room.map, Cell{50, 10}, room.everything(), 4.0, 1, {Cell{50, 70}, Cell{90, 50}});
  EXPECT_NEAR(*d.metres_to(Cell{50, 10}), 0.0, 1e-9);
  EXPECT_NEAR(*d.metres_to(Cell{50, 70}), 3.0, 1e-9) << "60 straight cells";
  // A diagonal: 40 diagonal cells = 2.83 m; the chamfer's 7/5 gives 2.80 (1 % short).
  EXPECT_NEAR(*d.metres_to(Cell{90, 50}), 40 * 0.05 * std::sqrt(2.0), 0.05);
}

TEST(TravelDistances, AWallIsWalkedRound) {
  Room room;
  room.wall_at_column(50, 0, 80);  // a wall from the top edge to row 80: the way round is below it
  TravelDistances d;
  d.compute(room.map, Cell{40, 40}, room.everything(), 4.0, 1, {Cell{40, 60}});
  const double across = *d.metres_to(Cell{40, 60});
  // Straight: 1 m through the wall. Round its end at row 81 in 8-connected moves: twice 10
  // diagonal and 31 straight cells, 2 x (10 x 1.4 + 31) x 0.05 = 4.5 m.
  EXPECT_NEAR(across, 4.5, 1e-9);
}

TEST(TravelDistances, ACellWalledInIsNotReachedAndTheWindowBounds) {
  Room room;
  room.wall_at_column(50, 0, 99);  // wall to wall
  TravelDistances d;
  d.compute(room.map, Cell{40, 40}, room.everything(), 4.0, 1, {Cell{40, 60}, Cell{40, 120}});
  EXPECT_FALSE(d.metres_to(Cell{40, 60}).has_value());
  EXPECT_FALSE(d.metres_to(Cell{40, 120}).has_value()) << "outside the window";
  d.compute(room.map, Cell{40, 40}, CellBounds{30, 50, 30, 49}, 4.0, 1, {Cell{60, 40}, Cell{40, 45}});
  EXPECT_FALSE(d.metres_to(Cell{60, 40}).has_value()) << "outside the window: not reached";
  EXPECT_NEAR(*d.metres_to(Cell{40, 45}), 0.25, 1e-9);
  d.compute(room.map, Cell{10, 10}, CellBounds{30, 50, 30, 49}, 4.0, 1, {Cell{40, 45}});
  EXPECT_FALSE(d.metres_to(Cell{40, 45}).has_value()) << "a start outside the window reaches nothing";
}

TEST(TravelDistances, UnknownCellsCostTheFactor) {
  OccupancyMap map{GridTransform{0, 0, 0.05}, 100, 100, 0.18};  // all unknown
  for (int c = 0; c <= 20; ++c) map.mark_free(Cell{50, c});     // 1 m of free floor, then unknown
  TravelDistances d;
  d.compute(map, Cell{50, 0}, CellBounds{0, 99, 0, 99}, 4.0, 1, {Cell{50, 20}, Cell{50, 40}});
  EXPECT_NEAR(*d.metres_to(Cell{50, 20}), 1.0, 1e-9);
  EXPECT_NEAR(*d.metres_to(Cell{50, 40}), 1.0 + 4.0 * 1.0, 1e-9) << "the unknown metre costs four";
}

// On 20 cm blocks (4 x 4 cells): a wall one cell thick still blocks, distances come in block
// steps, and a cell whose block holds the wall (a frontier beside it) is reached from the
// block next to it.
TEST(TravelDistances, OnBlocksAThinWallStillBlocksAndACellBesideItIsReached) {
  Room room;
  room.wall_at_column(50, 0, 80);
  TravelDistances d;
  d.compute(room.map, Cell{40, 40}, room.everything(), 4.0, 4, {Cell{40, 44}, Cell{40, 60}, Cell{40, 49}});
  EXPECT_NEAR(*d.metres_to(Cell{40, 44}), 0.2, 1e-9) << "one block east";
  const double across = *d.metres_to(Cell{40, 60});
  EXPECT_GT(across, 4.0) << "round the wall's end, not through it";
  EXPECT_LT(across, 5.0);
  const double beside_wall = *d.metres_to(Cell{40, 49});  // its block (columns 48-51) holds the wall
  EXPECT_NEAR(beside_wall, 0.4, 1e-9) << "reached from the block west of it, 0.2 m on";
  room.wall_at_column(50, 0, 99);
  d.compute(room.map, Cell{40, 40}, room.everything(), 4.0, 4, {Cell{40, 60}});
  EXPECT_FALSE(d.metres_to(Cell{40, 60}).has_value()) << "wall to wall: the far side is not reached";
}

// The search ends at the farthest target: each target reads what the whole field says of it
// (the field measured with every cell a target), and a cell beyond them reads as not walked.
TEST(TravelDistances, TheSearchEndsAtTheFarthestTargetWithTheWholeFieldsDistances) {
  Room room;
  room.wall_at_column(50, 0, 80);
  std::vector<Cell> every_cell;
  for (int r = 0; r < 100; ++r)
    for (int c = 0; c < 100; ++c) every_cell.push_back(Cell{r, c});
  TravelDistances whole, bounded;
  whole.compute(room.map, Cell{40, 40}, room.everything(), 4.0, 4, every_cell);
  const std::vector<Cell> targets{Cell{40, 60}, Cell{40, 49}, Cell{20, 20}};
  bounded.compute(room.map, Cell{40, 40}, room.everything(), 4.0, 4, targets);
  for (const Cell& t : targets) EXPECT_EQ(*bounded.metres_to(t), *whole.metres_to(t)) << t.row << "," << t.col;
  ASSERT_TRUE(whole.metres_to(Cell{0, 99}).has_value());
  EXPECT_FALSE(bounded.metres_to(Cell{0, 99}).has_value()) << "beyond the farthest target: not walked";
  bounded.compute(room.map, Cell{40, 40}, room.everything(), 4.0, 4, {});
  EXPECT_FALSE(bounded.metres_to(Cell{40, 60}).has_value()) << "no target: nothing walked";
}

// The base's frontiers carry the walk (frontiers.walk_distance), not the straight line: a room
// split by a wall with a gap at its far end, open to the unknown only beyond the wall. As
// shipped the opening's frontier is the walk round the wall away; with the walk off, the
// straight line through it.
double distance_to_the_frontier_beyond_the_wall(bool walk) {
  ReactiveConfig config = testing::shipped_config();
  config.frontiers.walk_distance = walk;
  RobotState robot;
  robot.pose = Pose3{0.5, 0.5, 0, 0};
  robot.have_pose = true;
  FloorMaps maps(config, robot);
  maps.update_floor(ActionKind::TurnLeft);
  OccupancyMap& map = maps.here().occupancy;
  const GridTransform& t = map.transform();
  const auto cell = [&](double x, double y) { return t.world_to_cell(x, y); };
  for (double x = 0.025; x < 2.0; x += 0.05)
    for (double y = 0.025; y < 3.0; y += 0.05) map.mark_free(cell(x, y));
  for (double y = -0.025; y < 3.05; y += 0.05) map.mark_obstacle(cell(-0.025, y));
  for (double x = -0.025; x < 2.05; x += 0.05) map.mark_obstacle(cell(x, -0.025)), map.mark_obstacle(cell(x, 3.025));
  for (double y = 1.2; y < 3.05; y += 0.05) map.mark_obstacle(cell(2.025, y));  // the east wall, open below y 1.2
  for (double y = 0.0; y < 2.6; y += 0.05) map.mark_obstacle(cell(1.025, y));   // the splitting wall, a gap above
  maps.update_frontiers(0, TargetSuppression{});
  const auto& frontiers = maps.here().frontiers;
  EXPECT_EQ(frontiers.size(), 1u);
  return frontiers.empty() ? 0.0 : frontiers.front().distance_m;
}

TEST(TravelDistances, AreWhatTheBasesFrontiersAreRankedBy) {
  const double straight = distance_to_the_frontier_beyond_the_wall(false);
  EXPECT_NEAR(straight, 1.5, 0.3) << "the straight line through the wall";
  EXPECT_GT(distance_to_the_frontier_beyond_the_wall(true), straight + 2.0) << "round by the gap";
}

}  // namespace
}  // namespace fsnav::reactive_base
