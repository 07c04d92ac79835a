#include <gtest/gtest.h>

#include "fsnav/reactive_base/occupancy_map.hpp"
#include "fsnav/reactive_base/value_map.hpp"
#include "fsnav/reactive_base/view_scan.hpp"
#include "synthetic_world.hpp"

namespace fsnav::reactive_base {
namespace {

struct WallScene {
  testing::SyntheticWorld world{10.0};
  CameraModel camera = testing::test_camera();
  Pose3 pose{3.0, 5.0, 0.0, 0.0};
  MapConfig config;
  OccupancyMap map{GridTransform{0, 0, 0.05}, 200, 200, 0.18};
  std::vector<VisibleCell> visible;

  WallScene() {
    world.add_box(testing::Box{5.0, 2.0, 5.1, 8.0, 2.5});  // a wall 2 m ahead of the camera
    config.depth_stride = 2;
    const auto depth = world.render_depth(camera, pose);
    const ViewScan scan = scan_depth(camera, depth, pose, config);
    visible = visible_cells(scan, map.transform(), map.rows(), map.cols());
    map.integrate(scan, visible);
  }
  CellState at(double x, double y) const { return map.state(map.transform().world_to_cell(x, y)); }
};

TEST(OccupancyMap, WallAtKnownDistanceLandsInTheRightCells) {
  WallScene s;
  EXPECT_EQ(s.at(5.02, 5.0), CellState::Obstacle);
  EXPECT_EQ(s.at(5.02, 5.8), CellState::Obstacle);
  for (double x = 3.1; x < 4.85; x += 0.1) EXPECT_EQ(s.at(x, 5.0), CellState::Free) << "x " << x;
  EXPECT_EQ(s.at(5.5, 5.0), CellState::Unknown);  // behind the wall: occluded
  EXPECT_EQ(s.at(2.0, 5.0), CellState::Unknown);  // behind the camera
  EXPECT_EQ(s.at(4.0, 8.0), CellState::Unknown);  // outside the field of view
  // The agent-radius band: 0.15 m in front of the wall is inflated, 0.3 m is not.
  EXPECT_TRUE(s.map.inflated(s.map.transform().world_to_cell(4.88, 5.0)));
  EXPECT_FALSE(s.map.inflated(s.map.transform().world_to_cell(4.7, 5.0)));
  EXPECT_GT(s.map.explored_m2(), 2.0);
}

TEST(ViewScan, RejectsDepthOfTheWrongSizeAndBadIntrinsics) {
  CameraModel cam = testing::test_camera();
  EXPECT_EQ(validate_view(cam, 160 * 120), "");
  EXPECT_NE(validate_view(cam, 100).find("needs 19200"), std::string::npos);
  cam.fx = 0;
  EXPECT_NE(validate_view(cam, 160 * 120).find("focal"), std::string::npos);
  cam = testing::test_camera();
  cam.max_depth_m = 0.1;
  EXPECT_NE(validate_view(cam, 160 * 120).find("depth range"), std::string::npos);
}

TEST(ValueMap, ConeConfidenceFollowsTheFormula) {
  const double hfov = 79.0 * M_PI / 180.0;
  EXPECT_DOUBLE_EQ(cone_confidence(0.0, hfov), 1.0);
  EXPECT_NEAR(cone_confidence(hfov / 2, hfov), 0.25, 1e-12);
  EXPECT_NEAR(cone_confidence(-hfov / 4, hfov), 0.25 + 0.75 * 0.5, 1e-12);
}

TEST(ValueMap, FusionMatchesTheFormulasOnAHandCase) {
  FusedValue v = fuse_value(FusedValue{}, 0.8f, 0.5f);  // first sight: taken as is
  EXPECT_FLOAT_EQ(v.value, 0.8f);
  EXPECT_FLOAT_EQ(v.confidence, 0.5f);
  v = fuse_value(v, 0.2f, 1.0f);
  // v = (0.5·0.8 + 1·0.2)/1.5 = 0.4; c = (0.25 + 1)/1.5 = 0.8333
  EXPECT_NEAR(v.value, 0.4, 1e-6);
  EXPECT_NEAR(v.confidence, 1.25 / 1.5, 1e-6);
}

TEST(ValueMap, ViewsFuseOnlyWhereTheyReach) {
  WallScene s;
  ValueMap values(s.map.transform(), 200, 200);
  values.integrate(s.visible, s.camera.hfov_rad, 0.6f);
  values.integrate(s.visible, s.camera.hfov_rad, 0.2f);
  const FusedValue axis = values.at(s.map.transform().world_to_cell(4.0, 5.0));
  EXPECT_NEAR(axis.value, 0.4, 1e-3);        // equal confidences on the axis: the mean
  EXPECT_NEAR(axis.confidence, 1.0, 2e-2);
  EXPECT_EQ(values.at(s.map.transform().world_to_cell(6.0, 5.0)).confidence, 0.0f);  // occluded
  EXPECT_NEAR(values.mean_around(4.0, 5.0, 0.3), 0.4, 1e-3);
}

}  // namespace
}  // namespace fsnav::reactive_base
