// Searched rooms (docs/reactive_base.md): cells seen free and near in frames without a goal
// candidate are searched, and a frontier among them keeps only the unsearched share of its value.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "fsnav/reactive_base/floor_maps.hpp"
#include "fsnav/reactive_base/frontiers.hpp"
#include "fsnav/reactive_base/searched_map.hpp"
#include "shipped_config.hpp"
#include "synthetic_world.hpp"

namespace fsnav::reactive_base {
namespace {

const GridTransform kTransform{0, 0, 0.05};

VisibleCell cell_at(double x, double y, float range_m, bool free = true) {
  return VisibleCell{kTransform.world_to_cell(x, y), range_m, 0.0f, free};
}

TEST(SearchedRooms, OnlyFreeCellsWithinTheRangeCountAView) {
  SearchedMap searched(kTransform, 100, 100);
  searched.integrate({cell_at(1, 1, 2.0f), cell_at(2, 1, 3.5f), cell_at(3, 1, 1.0f, false)}, 3.0);
  EXPECT_EQ(searched.views(kTransform.world_to_cell(1, 1)), 1);
  EXPECT_EQ(searched.views(kTransform.world_to_cell(2, 1)), 0) << "beyond the detector's reliable range";
  EXPECT_EQ(searched.views(kTransform.world_to_cell(3, 1)), 0) << "a surface, not free floor";
  for (int k = 0; k < 300; ++k) searched.integrate({cell_at(1, 1, 2.0f)}, 3.0);
  EXPECT_EQ(searched.views(kTransform.world_to_cell(1, 1)), 255) << "the count saturates";
}

TEST(SearchedRooms, TheFractionIsOverTheSeenCellsAround) {
  SearchedMap searched(kTransform, 100, 100);
  ValueMap seen(kTransform, 100, 100);
  EXPECT_EQ(searched_fraction(searched, seen, 1.0, 1.0, 0.2, 3), 0.0) << "nothing seen";
  std::vector<VisibleCell> disc;  // a square of cells round (1, 1), each once
  for (int row = 14; row <= 26; ++row)
    for (int col = 14; col <= 26; ++col) disc.push_back(VisibleCell{Cell{row, col}, 1.0f, 0.0f, true});
  seen.integrate(disc, 1.5, 0.3f);
  for (int k = 0; k < 3; ++k) searched.integrate(disc, 3.0);
  EXPECT_NEAR(searched_fraction(searched, seen, 1.0, 1.0, 0.2, 3), 1.0, 1e-9) << "three views each";
  EXPECT_NEAR(searched_fraction(searched, seen, 1.0, 1.0, 0.2, 6), 0.5, 1e-9) << "half the views needed";
  EXPECT_EQ(searched_fraction(searched, seen, 1.0, 1.0, 0.2, 0), 0.0) << "off";
}

// A corridor from x 0 to 6 m open at both ends, the robot at x 2: the west end is nearer and
// reads higher, the east end reads as a cue too.
struct Corridor {
  ReactiveConfig config = testing::shipped_config();
  RobotState robot;
  std::unique_ptr<FloorMaps> maps;

  explicit Corridor(int searched_views = testing::shipped_config().frontiers.searched_views) {
    config.frontiers.searched_views = searched_views;
    robot.pose = Pose3{2.0, 1.5, 0, 0};
    robot.have_pose = true;
    maps = std::make_unique<FloorMaps>(config, robot);
    maps->update_floor(ActionKind::TurnLeft);
    OccupancyMap& map = maps->here().occupancy;
    const GridTransform& t = map.transform();
    for (double x = 0.025; x < 6.0; x += 0.05)
      for (double y = 0.525; y < 2.5; y += 0.05) map.mark_free(t.world_to_cell(x, y));
    for (double x = -0.025; x < 6.05; x += 0.05) {
      map.mark_obstacle(t.world_to_cell(x, 0.475));
      map.mark_obstacle(t.world_to_cell(x, 2.525));
    }
    seen_around(0.5, 0.35f);
    seen_around(5.5, 0.3f);
  }

  // The corridor's cells within 1 m of x, each once, seen at `range_m`.
  std::vector<VisibleCell> around(double x, float range_m) const {
    std::vector<VisibleCell> cells;
    const GridTransform& t = maps->here().values.transform();
    const Cell low = t.world_to_cell(x - 1.0, 0.525), high = t.world_to_cell(x + 1.0, 2.475);
    for (int row = low.row; row <= high.row; ++row)
      for (int col = low.col; col <= high.col; ++col) cells.push_back(VisibleCell{Cell{row, col}, range_m, 0.0f, true});
    return cells;
  }
  void seen_around(double x, float value) { maps->here().values.integrate(around(x, 5.0f), 1.5, value); }
  void searched_around(double x, int frames) {
    for (int k = 0; k < frames; ++k) maps->here().searched.integrate(around(x, 1.0f), config.objects.evidence_range_m);
  }

  const Frontier& end(bool east) {
    maps->update_frontiers(0, TargetSuppression{});
    const auto& frontiers = maps->here().frontiers;
    EXPECT_EQ(frontiers.size(), 2u);
    return *std::find_if(frontiers.begin(), frontiers.end(),
                         [&](const Frontier& f) { return (f.waypoint.x() > 3.0) == east; });
  }
  uint32_t chosen() { return best_frontier(maps->here().frontiers, config.frontiers)->id; }
};

TEST(SearchedRooms, ASearchedCueGivesWayToOneNotSearched) {
  Corridor corridor;
  ASSERT_GT(corridor.config.frontiers.searched_views, 0) << "shipped on";
  const uint32_t west = corridor.end(false).id;
  EXPECT_EQ(corridor.chosen(), west) << "the nearer, higher cue";
  const int views = corridor.config.frontiers.searched_views;
  corridor.searched_around(0.5, views - 1);
  EXPECT_NEAR(corridor.end(false).value, 0.35 / views, 1e-6) << "one view short of searched: a share of the cue left";
  corridor.searched_around(0.5, 1);
  EXPECT_NEAR(corridor.end(false).value, 0.0, 1e-9) << "searched: its cue is spent";
  EXPECT_NEAR(corridor.end(true).value, 0.3, 1e-6) << "the east end keeps its own";
  EXPECT_EQ(corridor.chosen(), corridor.end(true).id) << "the cue not yet searched, 4 m away";
}

TEST(SearchedRooms, OffTheValueIsTheValueMapsAlone) {
  Corridor corridor(0);
  corridor.searched_around(0.5, 10);
  EXPECT_NEAR(corridor.end(false).value, 0.35, 1e-6);
  EXPECT_EQ(corridor.chosen(), corridor.end(false).id);
}

// Through map_view: a frame that shows a goal candidate searches nothing, one that does not
// searches what it shows near and free.
TEST(SearchedRooms, AFrameWithAGoalCandidateSearchesNothing) {
  ReactiveConfig config = testing::shipped_config();
  RobotState robot;
  robot.pose = Pose3{1.0, 2.0, 0, 0};
  robot.have_pose = true;
  FloorMaps maps(config, robot);
  maps.update_floor(ActionKind::TurnLeft);
  testing::SyntheticWorld world(6.0);
  StepInput input;
  input.pose = robot.pose;
  input.camera = testing::test_camera();
  const std::vector<uint16_t> depth = world.render_depth(input.camera, robot.pose);
  input.depth_mm = depth;
  const GridTransform& t = maps.here().searched.transform();
  const Cell near = t.world_to_cell(2.0, 2.0), far = t.world_to_cell(4.5, 2.0);  // 1 m and 3.5 m ahead
  maps.map_view(input, true);
  EXPECT_EQ(maps.here().searched.views(near), 0) << "a goal candidate in view";
  maps.map_view(input, false);
  EXPECT_EQ(maps.here().searched.views(near), 1);
  EXPECT_EQ(maps.here().searched.views(far), 0) << "seen, beyond the detector's reliable range";
  EXPECT_GT(maps.here().values.at(far).confidence, 0.0f) << "(in view)";
}

TEST(SearchedRooms, TheViewsNeededAreValidatedAtStart) {
  const std::string error = testing::refusal_with("searched_views: 3 ", "searched_views: 300 ");
  EXPECT_NE(error.find("frontiers.searched_views"), std::string::npos) << "accepted 300 views: " << error;
}

}  // namespace
}  // namespace fsnav::reactive_base
