#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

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

// clear_bin_of answers without atan2 and tan; wherever it answers, it must be bin_of's bin of
// the direction's bearing. Random directions, and directions on the bins' and the field of
// view's edges, where it must defer (kUndecided) rather than guess.
TEST(ViewScan, ClearBinOfIsBinOfTheBearingOrDefers) {
  const CameraModel camera = testing::test_camera(640, 480);
  MapConfig config;
  config.depth_stride = 4;
  const std::vector<uint16_t> depth(static_cast<size_t>(camera.width) * camera.height, 0);
  const ViewScan scan = scan_depth(camera, depth, Pose3{0, 0, 0, 0.3}, config);
  int answered = 0, deferred = 0;
  const auto check = [&](double forward, double left) {
    const int clear = scan.clear_bin_of(forward, left);
    if (clear == ViewScan::kUndecided) {
      ++deferred;
      return;
    }
    ++answered;
    ASSERT_EQ(clear, scan.bin_of(std::atan2(left, forward))) << "forward " << forward << " left " << left;
  };
  uint64_t state = 12345;
  const auto uniform = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) * 0x1.0p-53;
  };
  for (int i = 0; i < 200000; ++i) {
    const double bearing = (uniform() * 2 - 1) * M_PI, range = 0.05 + 10 * uniform();
    check(range * std::cos(bearing), range * std::sin(bearing));
  }
  EXPECT_GT(answered, 60000);
  const int random_deferred = deferred;
  // Each bin edge (column k·stride) and both edges of the field of view, exactly and a hair off.
  for (int k = 0; k <= scan.bins(); ++k) {
    const double tangent = (scan.cx - k * scan.stride) / scan.fx;
    for (const double nudge : {-1e-13, 0.0, 1e-13}) check(2.0, 2.0 * (tangent + nudge));
  }
  for (const double side : {-1.0, 1.0}) {
    for (const double nudge : {-1e-12, 0.0, 1e-12}) {
      const double edge = side * (camera.hfov_rad / 2 + nudge);
      check(std::cos(edge), std::sin(edge));
    }
  }
  EXPECT_GT(deferred - random_deferred, scan.bins());
  check(0.0, 0.0);
  check(-1.0, 0.0);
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
