// The stair search (docs/reactive_base.md, "Looking for stairs"): on a floor with no cue over a
// floor-stall window and no floor known beyond it, frontiers that views showed as the hall come
// before the rooms off it.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "drawn_floor.hpp"

namespace fsnav::reactive_base {
namespace {

// The drawn corridor, a floor-stall window on it already.
struct Corridor : testing::DrawnCorridor {
  Corridor() { been_on_the_floor_for(config.triggers.floor_stall_window); }
};

TEST(StairSearch, AFrontierTheViewsShowedAsTheHallComesFirst) {
  Corridor corridor;
  const uint32_t west = corridor.end(false).id;
  EXPECT_EQ(corridor.chosen(), west) << "no word on rooms: the nearer end";
  corridor.seen_around(corridor.maps->here().stair_rooms, 5.5, 0.9f);
  const Frontier& east = corridor.end(true);
  EXPECT_NEAR(east.stair_room, 0.9, 1e-6);
  EXPECT_EQ(corridor.end(false).stair_room, 0.0) << "the west end was not seen as the hall";
  EXPECT_EQ(corridor.chosen(), corridor.end(true).id) << "the hall 2 m farther comes first";
}

TEST(StairSearch, BeginsAfterAFloorStallWindowOnTheFloor) {
  Corridor corridor;
  corridor.seen_around(corridor.maps->here().stair_rooms, 5.5, 0.9f);
  corridor.been_on_the_floor_for(corridor.config.triggers.floor_stall_window - 1);  // update_frontiers adds one
  EXPECT_EQ(corridor.end(true).stair_room, 0.0) << "the rooms near the start first";
  EXPECT_NEAR(corridor.end(true).stair_room, 0.9, 1e-6) << "a window without a cue: the search is on";
}

// A stall starts the stall test's window afresh, not the robot's time on the floor: the search
// goes on for a robot that stays.
TEST(StairSearch, GoesOnPastAFloorStall) {
  Corridor corridor;
  corridor.seen_around(corridor.maps->here().stair_rooms, 5.5, 0.9f);
  corridor.maps->here().explored_history.clear();  // what a stall does
  EXPECT_NEAR(corridor.end(true).stair_room, 0.9, 1e-6);
}

TEST(StairSearch, EndsWhenTheFloorShowsACue) {
  Corridor corridor;
  corridor.seen_around(corridor.maps->here().stair_rooms, 5.5, 0.9f);
  corridor.seen_around(corridor.maps->here().values, 0.5, 0.3f);  // a cue at the west end
  EXPECT_EQ(corridor.end(true).stair_room, 0.0);
  EXPECT_EQ(corridor.chosen(), corridor.end(false).id) << "the cue, not the hall";
}

// Cues that had `stair_search_past_cues_windows` windows to pay no longer end it: decoy rooms on
// a large floor without the goal kept the robot from the stair until the step limit.
TEST(StairSearch, ACueEndsItOnlyUntilTheFloorHadItsWindowsForCues) {
  ReactiveConfig config = testing::shipped_config();
  ASSERT_EQ(config.frontiers.stair_search_past_cues_windows, 2);
  for (const int windows : {2, 0}) {
    config.frontiers.stair_search_past_cues_windows = windows;
    testing::DrawnCorridor corridor(config);
    corridor.seen_around(corridor.maps->here().stair_rooms, 5.5, 0.9f);
    corridor.seen_around(corridor.maps->here().values, 0.5, 0.3f);  // a cue at the west end
    corridor.been_on_the_floor_for(2 * config.triggers.floor_stall_window - 2);  // update_frontiers adds one
    EXPECT_EQ(corridor.end(true).stair_room, 0.0) << "the cue holds it off for " << windows << " windows";
    corridor.been_on_the_floor_for(2 * config.triggers.floor_stall_window);
    if (windows == 0) {
      EXPECT_EQ(corridor.end(true).stair_room, 0.0) << "0: a cue always ends it";
    } else {
      EXPECT_NEAR(corridor.end(true).stair_room, 0.9, 1e-6) << "two windows on the floor: the cue no longer does";
    }
  }
}

TEST(StairSearch, EndsOnceAFloorBeyondTheVisitedOnesIsKnown) {
  Corridor corridor;
  corridor.seen_around(corridor.maps->here().stair_rooms, 5.5, 0.9f);
  FloorState& here = corridor.maps->here();
  here.passages.push_back(StairLandmark{Eigen::Vector2d(0.5, 1.5), true, false, here.index + 1, 0.0, std::nullopt});
  EXPECT_TRUE(corridor.maps->unvisited_floor_known());
  EXPECT_EQ(corridor.end(true).stair_room, 0.0) << "a stair up is known: the floor rules take it from here";
  EXPECT_EQ(corridor.chosen(), corridor.end(false).id);
}

// The room classifier's word on each frame is fused over the cells the frame saw.
TEST(StairSearch, TheHallLayerIsWhatTheRoomClassifierSaidOfEachView) {
  testing::OneView view(4.0);
  FloorMaps& maps = *view.maps;
  view.input.room_probabilities = {{"bedroom", 0.7f}, {"hallway", 0.2f}};
  const std::vector<VisibleCell> seen = maps.map_view(view.input, false);
  ASSERT_FALSE(seen.empty());
  const Cell ahead = view.cell(2.0, 2.0);
  EXPECT_NEAR(maps.here().stair_rooms.at(ahead).value, 0.2, 1e-6);
  view.input.room_probabilities = {{"hallway", 0.8f}, {"bedroom", 0.1f}};
  maps.map_view(view.input, false);
  EXPECT_NEAR(maps.here().stair_rooms.at(ahead).value, 0.5, 1e-6) << "two equal views: the mean";
  EXPECT_EQ(maps.here().stair_rooms.at(view.cell(0.3, 2.0)).confidence, 0.0f) << "not in view: no word";
  view.input.room_probabilities.clear();
  maps.map_view(view.input, false);
  EXPECT_NEAR(maps.here().stair_rooms.at(ahead).value, 0.5, 1e-6) << "no room in view: nothing said";
}

}  // namespace
}  // namespace fsnav::reactive_base
