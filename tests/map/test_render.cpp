// The picture: trajectory, map cells and ground truth land on the pixels their world
// coordinates say.
#include <gtest/gtest.h>

#include "fsnav/map/render.hpp"
#include "sample_log.hpp"

namespace fsnav::map {
namespace {

using testing::sample_log;

Rgb pixel(const MapPicture& p, double x, double y, int panel) {
  const auto [col, row] = p.pixel_of(x, y, panel);
  EXPECT_GE(col, 0);
  EXPECT_GE(row, 0);
  EXPECT_LT(col, p.image.width);
  EXPECT_LT(row, p.image.height);
  const uint8_t* px = p.image.at(row, col);
  return Rgb{px[0], px[1], px[2]};
}

// 8 m × 4 m: the logged 5 m × 4 m room plus an unexplored part to the east, walls around,
// and the chair the robot never reached.
building::Building sample_building() {
  building::Building b;
  b.name = "sample";
  building::Floor f;
  f.index = 0;
  f.grid = GridTransform{0.0, 0.0, 0.05};
  f.navigable = building::make_mask(80, 160, 0);
  for (int r = 4; r < 76; ++r)
    for (int c = 4; c < 156; ++c) f.navigable.at(r, c) = 1;
  f.rooms = building::make_mask(80, 160, 0);
  b.floors.push_back(f);
  building::ObjectBox chair;
  chair.id = 1;
  chair.category = "chair";
  chair.x_min = 6.5;
  chair.x_max = 7.0;
  chair.y_min = 1.0;
  chair.y_max = 1.5;
  chair.z_max = 0.8;
  b.objects.push_back(chair);
  building::derive_masks(b);
  return b;
}

TEST(MapRender, TrajectoryPixelsAreWhereThePosesAre) {
  const auto picture = render_map(sample_log(), nullptr, RenderOptions{});
  ASSERT_TRUE(picture) << picture.error();
  // Between the markers: start at 1.0 with its 0.6 m heading, the trigger at 2.5, the stop
  // at 4.0; on the right the keyframes at 1.0 and 2.0 with 0.35 m headings.
  for (double x : {1.7, 1.8, 2.0, 3.0, 3.2, 3.4}) EXPECT_EQ(pixel(*picture, x, 2.0, 0), kTrajectoryColour) << x;
  for (double x : {1.7, 1.8, 2.8, 3.2, 3.4}) EXPECT_EQ(pixel(*picture, x, 2.0, 1), kTrajectoryColour) << x;
  // Away from it: no trajectory colour.
  for (double y : {1.0, 3.0}) {
    EXPECT_NE(pixel(*picture, 1.8, y, 0), kTrajectoryColour);
    EXPECT_NE(pixel(*picture, 1.8, y, 1), kTrajectoryColour);
  }
}

TEST(MapRender, CellsShowOccupancyHeatAndRooms) {
  const auto picture = render_map(sample_log(), nullptr, RenderOptions{});
  ASSERT_TRUE(picture) << picture.error();
  EXPECT_EQ(pixel(*picture, 0.03, 0.03, 0), kObstacleColour);
  EXPECT_EQ(pixel(*picture, 0.03, 0.03, 1), kObstacleColour);
  EXPECT_EQ(pixel(*picture, 4.7, 3.0, 0), kUnknownColour);
  EXPECT_EQ(pixel(*picture, 4.7, 3.0, 1), kUnknownColour);
  // Seen free cells carry the heat on the left, and it rises with x (the value does).
  const Rgb cold = pixel(*picture, 0.5, 1.0, 0), hot = pixel(*picture, 4.3, 1.0, 0);
  EXPECT_NE(cold, kFreeColour);
  EXPECT_NE(cold, hot);
  // Room tints on the right: kitchen and bedroom differ; a free cell without a room is white.
  const Rgb kitchen = pixel(*picture, 1.0, 1.0, 1), bedroom = pixel(*picture, 3.0, 1.0, 1);
  EXPECT_NE(kitchen, kFreeColour);
  EXPECT_NE(bedroom, kFreeColour);
  EXPECT_NE(kitchen, bedroom);
  EXPECT_EQ(pixel(*picture, 4.45, 3.0, 1), kFreeColour);
}

TEST(MapRender, GoalBoxComesFromTheBuildingAndWidensTheWindow) {
  const building::Building building = sample_building();
  const auto without = render_map(sample_log(), nullptr, RenderOptions{});
  const auto with = render_map(sample_log(), &building, RenderOptions{});
  ASSERT_TRUE(without && with);
  EXPECT_GT(with->panel_width, without->panel_width);  // 8 m of building instead of 5 m of map
  EXPECT_EQ(pixel(*with, 6.5, 1.25, 0), kGoalBoxColour);
  EXPECT_EQ(pixel(*with, 6.75, 1.0, 1), kGoalBoxColour);
  EXPECT_NE(pixel(*with, 6.75, 1.25, 0), kGoalBoxColour);  // an outline, not a fill
  // Unexplored building floor is not drawn as plain unknown.
  EXPECT_NE(pixel(*with, 5.5, 3.0, 0), kUnknownColour);
  // No chair in the building of another category: nothing drawn there.
  auto other = sample_log();
  other.goal_category = "bed";
  const auto bed = render_map(other, &building, RenderOptions{});
  ASSERT_TRUE(bed);
  EXPECT_NE(pixel(*bed, 6.5, 1.25, 0), kGoalBoxColour);
}

TEST(MapRender, DefaultFloorIsWhereTheEpisodeEnded) {
  auto log = sample_log();
  auto upper = log.floors[0];
  upper.floor = 1;
  log.floors.push_back(upper);
  log.trajectory.push_back(episode_log::LoggedPose{13, 1, 1.0, 1.0, 0.0, "stairs", "MOVE_FORWARD"});
  const auto picture = render_map(log, nullptr, RenderOptions{});
  ASSERT_TRUE(picture) << picture.error();
  EXPECT_EQ(picture->floor, 1);
  RenderOptions lower;
  lower.floor = 0;
  const auto first = render_map(log, nullptr, lower);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->floor, 0);
  EXPECT_EQ(pixel(*first, 3.0, 2.0, 0), kTrajectoryColour);
}

TEST(MapRender, FloorNotInTheLogIsAnError) {
  RenderOptions options;
  options.floor = 2;
  const auto picture = render_map(sample_log(), nullptr, options);
  ASSERT_FALSE(picture);
  EXPECT_NE(picture.error().find("floor 2"), std::string::npos) << picture.error();
  EXPECT_NE(picture.error().find("floors: 0"), std::string::npos) << picture.error();
}

}  // namespace
}  // namespace fsnav::map
