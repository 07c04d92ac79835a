// The stair search (docs/reactive_base.md, "Looking for stairs"): on a floor with no cue over a
// floor-stall window and no floor known beyond it, frontiers that views showed as the hall come
// before the rooms off it.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "fsnav/reactive_base/floor_maps.hpp"
#include "fsnav/reactive_base/frontiers.hpp"
#include "shipped_config.hpp"
#include "synthetic_world.hpp"

namespace fsnav::reactive_base {
namespace {

// A corridor 2 m wide from x 0 to 6 m, open to the unknown at both ends, the robot at x 2:
// the west end's frontier is 2 m away, the east end's 4 m.
struct Corridor {
  ReactiveConfig config = testing::shipped_config();
  RobotState robot;
  std::unique_ptr<FloorMaps> maps;

  Corridor() {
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
    been_on_the_floor_for(config.triggers.floor_stall_window);
  }

  // The floor's exploration record holds `steps` steps (what update_frontiers adds each step).
  void been_on_the_floor_for(int steps) {
    auto& history = maps->here().explored_history;
    history.assign(static_cast<size_t>(steps), 10.0);
  }

  // Views of the cells within 1 m of (x, 1.5) gave `value` to `layer`.
  static void seen_around(ValueMap& layer, double x, float value) {
    std::vector<VisibleCell> cells;
    const GridTransform& t = layer.transform();
    for (double cx = x - 1.0; cx <= x + 1.0; cx += 0.05)
      for (double cy = 0.525; cy < 2.5; cy += 0.05) cells.push_back(VisibleCell{t.world_to_cell(cx, cy), 1.0f, 0.0f, true});
    layer.integrate(cells, 1.5, value);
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

TEST(StairSearch, AFrontierTheViewsShowedAsTheHallComesFirst) {
  Corridor corridor;
  const uint32_t west = corridor.end(false).id;
  EXPECT_EQ(corridor.chosen(), west) << "no word on rooms: the nearer end";
  Corridor::seen_around(corridor.maps->here().stair_rooms, 5.5, 0.9f);
  const Frontier& east = corridor.end(true);
  EXPECT_NEAR(east.stair_room, 0.9, 1e-6);
  EXPECT_EQ(corridor.end(false).stair_room, 0.0) << "the west end was not seen as the hall";
  EXPECT_EQ(corridor.chosen(), corridor.end(true).id) << "the hall 2 m farther comes first";
}

TEST(StairSearch, BeginsAfterAFloorStallWindowOnTheFloor) {
  Corridor corridor;
  Corridor::seen_around(corridor.maps->here().stair_rooms, 5.5, 0.9f);
  corridor.been_on_the_floor_for(corridor.config.triggers.floor_stall_window - 1);  // update_frontiers adds one
  EXPECT_EQ(corridor.end(true).stair_room, 0.0) << "the rooms near the start first";
  EXPECT_NEAR(corridor.end(true).stair_room, 0.9, 1e-6) << "a window without a cue: the search is on";
}

TEST(StairSearch, EndsWhenTheFloorShowsACue) {
  Corridor corridor;
  Corridor::seen_around(corridor.maps->here().stair_rooms, 5.5, 0.9f);
  Corridor::seen_around(corridor.maps->here().values, 0.5, 0.3f);  // a cue at the west end
  EXPECT_EQ(corridor.end(true).stair_room, 0.0);
  EXPECT_EQ(corridor.chosen(), corridor.end(false).id) << "the cue, not the hall";
}

TEST(StairSearch, EndsOnceAFloorBeyondTheVisitedOnesIsKnown) {
  Corridor corridor;
  Corridor::seen_around(corridor.maps->here().stair_rooms, 5.5, 0.9f);
  FloorState& here = corridor.maps->here();
  here.passages.push_back(StairLandmark{Eigen::Vector2d(0.5, 1.5), true, false, here.index + 1, 0.0, std::nullopt});
  EXPECT_TRUE(corridor.maps->unvisited_floor_known());
  EXPECT_EQ(corridor.end(true).stair_room, 0.0) << "a stair up is known: the floor rules take it from here";
  EXPECT_EQ(corridor.chosen(), corridor.end(false).id);
}

// The room classifier's word on each frame is fused over the cells the frame saw.
TEST(StairSearch, TheHallLayerIsWhatTheRoomClassifierSaidOfEachView) {
  ReactiveConfig config = testing::shipped_config();
  RobotState robot;
  robot.pose = Pose3{1.0, 2.0, 0, 0};
  robot.have_pose = true;
  FloorMaps maps(config, robot);
  maps.update_floor(ActionKind::TurnLeft);
  testing::SyntheticWorld world(4.0);
  StepInput input;
  input.pose = robot.pose;
  input.camera = testing::test_camera();
  const std::vector<uint16_t> depth = world.render_depth(input.camera, robot.pose);
  input.depth_mm = depth;
  input.room_probabilities = {{"bedroom", 0.7f}, {"hallway", 0.2f}};
  const std::vector<VisibleCell> seen = maps.map_view(input, false);
  ASSERT_FALSE(seen.empty());
  const Cell ahead = maps.here().stair_rooms.transform().world_to_cell(2.0, 2.0);
  EXPECT_NEAR(maps.here().stair_rooms.at(ahead).value, 0.2, 1e-6);
  input.room_probabilities = {{"hallway", 0.8f}, {"bedroom", 0.1f}};
  maps.map_view(input, false);
  EXPECT_NEAR(maps.here().stair_rooms.at(ahead).value, 0.5, 1e-6) << "two equal views: the mean";
  const Cell behind = maps.here().stair_rooms.transform().world_to_cell(0.3, 2.0);
  EXPECT_EQ(maps.here().stair_rooms.at(behind).confidence, 0.0f) << "not in view: no word";
  input.room_probabilities.clear();
  maps.map_view(input, false);
  EXPECT_NEAR(maps.here().stair_rooms.at(ahead).value, 0.5, 1e-6) << "no room in view: nothing said";
}

}  // namespace
}  // namespace fsnav::reactive_base
