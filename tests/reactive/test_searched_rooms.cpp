// Searched rooms (docs/reactive_base.md): cells seen free and near in frames without a goal
// candidate are searched, and a frontier among them keeps only the unsearched share of its value.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "drawn_floor.hpp"
#include "fsnav/reactive_base/searched_map.hpp"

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

// The drawn corridor: the west end nearer and reading higher, the east end a cue too.
struct Corridor : testing::DrawnCorridor {
  explicit Corridor(int searched_views = testing::shipped_config().frontiers.searched_views)
      : DrawnCorridor(with_searched_views(searched_views)) {
    seen_around(maps->here().values, 0.5, 0.35f);
    seen_around(maps->here().values, 5.5, 0.3f);
  }
  static ReactiveConfig with_searched_views(int views) {
    ReactiveConfig c = testing::shipped_config();
    c.frontiers.searched_views = views;
    return c;
  }
  void searched_around(double x, int frames) {
    for (int k = 0; k < frames; ++k) maps->here().searched.integrate(cells_around(x), config.objects.evidence_range_m);
  }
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
  testing::OneView view(6.0);
  FloorMaps& maps = *view.maps;
  const Cell near = view.cell(2.0, 2.0), far = view.cell(4.5, 2.0);  // 1 m and 3.5 m ahead
  maps.map_view(view.input, true);
  EXPECT_EQ(maps.here().searched.views(near), 0) << "a goal candidate in view";
  maps.map_view(view.input, false);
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
