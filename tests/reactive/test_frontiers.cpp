#include <gtest/gtest.h>

#include "fsnav/reactive_base/frontiers.hpp"
#include "shipped_config.hpp"

namespace fsnav::reactive_base {
namespace {

// A 2 m × 2 m free room (rows/cols 40..80) walled on three sides, open to the east.
OccupancyMap drawn_room(double agent_radius) {
  OccupancyMap map(GridTransform{0, 0, 0.05}, 160, 160, agent_radius);
  for (int r = 40; r <= 80; ++r) {
    for (int c = 40; c <= 80; ++c) map.mark_free(Cell{r, c});
  }
  for (int k = 39; k <= 81; ++k) {
    map.mark_obstacle(Cell{39, k});
    map.mark_obstacle(Cell{81, k});
    map.mark_obstacle(Cell{k, 39});
  }
  return map;
}

TEST(Frontiers, OneFrontierOnTheOpenSideWithItsArcMidpoint) {
  const OccupancyMap map = drawn_room(0.0);
  const auto frontiers = extract_frontiers(map, 8);
  ASSERT_EQ(frontiers.size(), 1u);
  EXPECT_EQ(frontiers[0].size_cells, 41);
  EXPECT_EQ(frontiers[0].waypoint_cell.col, 80);
  EXPECT_EQ(frontiers[0].waypoint_cell.row, 60);
  EXPECT_NEAR(frontiers[0].waypoint.x(), 80.5 * 0.05, 1e-9);
}

TEST(Frontiers, InflationBandAndMinimumSizeFilter) {
  OccupancyMap map = drawn_room(0.18);
  // The 3 cells (≤ 0.18 m) next to the north and south walls are not frontier: 41 − 2·3 remain.
  auto frontiers = extract_frontiers(map, 8);
  ASSERT_EQ(frontiers.size(), 1u);
  EXPECT_EQ(frontiers[0].size_cells, 35);
  // A 3-cell gap in the west wall is below the minimum size.
  OccupancyMap gap = drawn_room(0.0);
  for (int r = 59; r <= 61; ++r) gap.mark_free(Cell{r, 39});
  frontiers = extract_frontiers(gap, 8);
  EXPECT_EQ(frontiers.size(), 1u);
  EXPECT_EQ(extract_frontiers(gap, 2).size(), 2u);
}

// A room whose only opening is narrow (how a doorway seen at a grazing angle enters the map):
// most free cells on it are in the inflation band, so only the fallback that admits band cells
// finds it; an enclosed room still has none either way.
TEST(Frontiers, ASliverInTheInflationBandIsAFrontierOnlyWhenBandCellsAreAllowed) {
  OccupancyMap map = drawn_room(0.18);
  // The east wall, with a 10-cell (0.5 m) opening onto unknown space: its middle cells are the
  // only ones farther than 0.18 m from the jambs, fewer than the minimum size of 8.
  for (int k = 39; k <= 81; ++k) {
    if (k >= 50 && k <= 59)
      map.mark_free(Cell{k, 81});
    else
      map.mark_obstacle(Cell{k, 81});
  }
  EXPECT_TRUE(extract_frontiers(map, 8).empty());
  const auto slivers = extract_frontiers(map, 8, FrontierCells::IncludingInflation);
  ASSERT_EQ(slivers.size(), 1u);
  EXPECT_GE(slivers[0].waypoint_cell.col, 81);
  OccupancyMap closed = drawn_room(0.18);
  for (int k = 39; k <= 81; ++k) closed.mark_obstacle(Cell{k, 81});
  EXPECT_TRUE(extract_frontiers(closed, 1, FrontierCells::IncludingInflation).empty());
}

TEST(Frontiers, EnclosedRoomHasNone) {
  OccupancyMap map = drawn_room(0.0);
  for (int k = 39; k <= 81; ++k) map.mark_obstacle(Cell{k, 81});
  EXPECT_TRUE(extract_frontiers(map, 1).empty());
}

TEST(Frontiers, TrackerKeepsIdsAndDiscoveryKeyframes) {
  const OccupancyMap map = drawn_room(0.0);
  FrontierTracker tracker(1.0);
  auto first = extract_frontiers(map, 8);
  tracker.track(first, 7);
  auto second = extract_frontiers(map, 8);
  tracker.track(second, 9);
  ASSERT_EQ(second.size(), 1u);
  EXPECT_EQ(second[0].id, first[0].id);
  EXPECT_EQ(second[0].discovery_keyframe_id, 7u);
}

Frontier frontier_at(uint32_t id, double value, double distance_m) {
  Frontier f;
  f.id = id;
  f.value = value;
  f.distance_m = distance_m;
  return f;
}

FrontierConfig ranking(double distance_weight_per_m, double cue_min_value = 0.0) {
  FrontierConfig c;
  c.distance_weight_per_m = distance_weight_per_m;
  c.cue_min_value = cue_min_value;
  return c;
}

// With no weight the choice is VLFM's argmax of value; a weight trades value for distance, so
// a value gap within the no-cue noise no longer sends the robot across the building.
TEST(Frontiers, TheBestFrontierTradesValueForDistanceByTheWeight) {
  const std::vector<Frontier> frontiers = {frontier_at(1, 0.15, 2.0), frontier_at(2, 0.17, 12.0)};
  EXPECT_EQ(best_frontier(frontiers, ranking(0.0))->id, 2u) << "argmax of value";
  EXPECT_EQ(best_frontier(frontiers, ranking(0.01))->id, 1u) << "0.02 of value is worth less than 10 m at 0.01/m";
  EXPECT_DOUBLE_EQ(frontier_utility(frontiers[1], ranking(0.01)), 0.17 - 0.12);
  const std::vector<Frontier> cue = {frontier_at(1, 0.12, 2.0), frontier_at(2, 0.25, 12.0)};
  EXPECT_EQ(best_frontier(cue, ranking(0.01))->id, 2u) << "a real cue is still worth the walk";
  const std::vector<Frontier> tie = {frontier_at(1, 0.2, 5.0), frontier_at(2, 0.2, 3.0)};
  EXPECT_EQ(best_frontier(tie, ranking(0.0))->id, 2u) << "equal utility: the nearer one";
  const std::vector<Frontier> none;
  EXPECT_TRUE(best_frontier(none, ranking(0.01)) == none.end());
}

// Below the cue level a value is the image-text score's noise: those frontiers rank by their
// distance alone, so the robot finishes what is near instead of crossing the floor after a
// noise gap. A stairwell's entrance 2 m away, at 0.12, lost to noise at 0.15-0.19 5-7 m off for
// 400 steps (hm3d-like cross-floor hm3d-b14:69, an upstairs start that never found the stair).
TEST(Frontiers, ValuesBelowTheCueLevelRankByDistanceAlone) {
  const std::vector<Frontier> noise = {frontier_at(1, 0.12, 2.0), frontier_at(2, 0.17, 6.0), frontier_at(3, 0.14, 4.0)};
  EXPECT_EQ(best_frontier(noise, ranking(0.01))->id, 2u) << "without the level the noise decides";
  EXPECT_EQ(best_frontier(noise, ranking(0.01, 0.18))->id, 1u) << "no cue anywhere: the nearest";
  EXPECT_DOUBLE_EQ(frontier_utility(noise[0], ranking(0.01, 0.18)), 0.18 - 0.02);
  const std::vector<Frontier> cue = {frontier_at(1, 0.12, 2.0), frontier_at(2, 0.30, 8.0)};
  EXPECT_EQ(best_frontier(cue, ranking(0.01, 0.18))->id, 2u) << "a cue 0.12 above the level is worth 6 m more";
  const std::vector<Frontier> far_cue = {frontier_at(1, 0.12, 2.0), frontier_at(2, 0.22, 12.0)};
  EXPECT_EQ(best_frontier(far_cue, ranking(0.01, 0.18))->id, 1u) << "a weak cue 10 m farther is not";
}

// In the stair search a frontier in the hall counts as nearer by the room classifier's word on
// it: the robot follows the corridor, where stairs open, before the rooms off it.
TEST(Frontiers, InTheStairSearchAHallFrontierCountsAsNearer) {
  FrontierConfig search = ranking(0.01, 0.18);
  search.stair_search_nearer_m = 10;
  std::vector<Frontier> frontiers = {frontier_at(1, 0.12, 2.0), frontier_at(2, 0.12, 8.0)};
  EXPECT_EQ(best_frontier(frontiers, search)->id, 1u) << "no word on rooms: the nearest";
  frontiers[1].stair_room = 0.8;  // 8 m off, counts as 0 m
  EXPECT_EQ(best_frontier(frontiers, search)->id, 2u) << "the hall 6 m farther comes first";
  EXPECT_DOUBLE_EQ(frontier_utility(frontiers[1], search), 0.18 - 0.01 * (8.0 - 8.0));
  frontiers[1].stair_room = 0.5;  // counts as 3 m: still farther than the room's 2 m
  EXPECT_EQ(best_frontier(frontiers, search)->id, 1u) << "a doubtful hall does not win 6 m";
  search.stair_search_nearer_m = 0;
  frontiers[1].stair_room = 1.0;
  EXPECT_EQ(best_frontier(frontiers, search)->id, 1u) << "off: distance alone";
}

TEST(Frontiers, TheStairSearchIsValidatedAtStart) {
  std::string error = testing::refusal_with("stair_search_nearer_m: 10 ", "stair_search_nearer_m: -1 ");
  EXPECT_NE(error.find("frontiers.stair_search_nearer_m"), std::string::npos) << "accepted -1 m: " << error;
  error = testing::refusal_with("stair_search_past_cues_windows: 2 ", "stair_search_past_cues_windows: -1 ");
  EXPECT_NE(error.find("frontiers.stair_search_past_cues_windows"), std::string::npos) << "accepted -1: " << error;
  error = testing::refusal_with("stair_search_room: hallway ", "stair_search_room: \"\" ");
  EXPECT_NE(error.find("frontiers.stair_search_room"), std::string::npos) << "accepted no room: " << error;
}

TEST(Frontiers, TheCueLevelIsValidatedAtStart) {
  const std::string error = testing::refusal_with("cue_min_value: 0.18 ", "cue_min_value: 1.5 ");
  EXPECT_NE(error.find("frontiers.cue_min_value"), std::string::npos) << "accepted a level of 1.5: " << error;
}

}  // namespace
}  // namespace fsnav::reactive_base
