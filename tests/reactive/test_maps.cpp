#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <set>
#include <utility>

#include "fsnav/reactive_base/grid.hpp"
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

// The view's bins, reaches, obstacle points and visible cells are those of the direct
// computation (a hypot, an atan2 and bin_of's tan for every depth sample and every cell of the
// cone's box), the reference below, over poses of a furnished room at 640×480.
struct ReferenceView {
  std::vector<float> reach_m;
  std::vector<Eigen::Vector2d> obstacle_xy;
  std::vector<VisibleCell> visible;
};

// scan_depth's obstacle points against the reference's: the same distinct points in the same
// order of first appearance (what the map's integration reads: a point marks its cell once),
// and no point the reference does not have.
::testing::AssertionResult same_obstacle_points(const std::vector<Eigen::Vector2d>& got,
                                                const std::vector<Eigen::Vector2d>& want) {
  const auto firsts = [](const std::vector<Eigen::Vector2d>& points) {
    std::vector<Eigen::Vector2d> out;
    std::set<std::pair<double, double>> seen;
    for (const Eigen::Vector2d& p : points)
      if (seen.emplace(p.x(), p.y()).second) out.push_back(p);
    return out;
  };
  if (firsts(got) != firsts(want)) return ::testing::AssertionFailure() << "not the same points in the same order";
  size_t j = 0;  // got is a subsequence of want
  for (const Eigen::Vector2d& p : got) {
    while (j < want.size() && want[j] != p) ++j;
    if (j++ == want.size()) return ::testing::AssertionFailure() << "a point out of the reference's order";
  }
  return ::testing::AssertionSuccess() << got.size() << " of " << want.size() << " points";
}

ReferenceView reference_view(const CameraModel& camera, const std::vector<uint16_t>& depth_mm, const Pose3& pose,
                             const MapConfig& config, const ViewScan& scan, const GridTransform& t, int rows, int cols) {
  const int stride = config.depth_stride, bins = std::max(1, camera.width / stride);
  std::vector<float> farthest(bins, 0.0f), nearest(bins, std::numeric_limits<float>::infinity());
  const double cos_yaw = std::cos(pose.yaw), sin_yaw = std::sin(pose.yaw);
  ReferenceView out;
  for (int v = stride / 2; v < camera.height; v += stride)
    for (int u = stride / 2; u < camera.width; u += stride) {
      const uint16_t mm = depth_mm[static_cast<size_t>(v) * camera.width + u];
      const double d = mm * 0.001;
      if (mm == 0 || d < camera.min_depth_m || d > camera.max_depth_m) continue;
      const Eigen::Vector3d p = back_project(camera, pose, u, v, d);
      const double dx = p.x() - pose.x, dy = p.y() - pose.y;
      const double forward = dx * cos_yaw + dy * sin_yaw, left = -dx * sin_yaw + dy * cos_yaw;
      const int bin = scan.bin_of(std::atan2(left, forward));
      if (bin < 0) continue;
      const auto range = static_cast<float>(std::hypot(forward, left));
      farthest[bin] = std::max(farthest[bin], range);
      if (p.z() >= config.obstacle_min_height_m && p.z() <= config.obstacle_max_height_m) {
        nearest[bin] = std::min(nearest[bin], range);
        out.obstacle_xy.emplace_back(p.x(), p.y());
      }
    }
  for (int b = 0; b < bins; ++b) out.reach_m.push_back(std::min(farthest[b], nearest[b]));
  const float max_reach = *std::max_element(out.reach_m.begin(), out.reach_m.end());
  const double reach = std::min<double>(max_reach, scan.max_range_m) + t.resolution;
  const auto half_cell = static_cast<float>(t.resolution / 2);
  for (int r = 0; r < rows; ++r)
    for (int c = 0; c < cols; ++c) {
      const double cx = t.origin_x + (c + 0.5) * t.resolution - pose.x, cy = t.origin_y + (r + 0.5) * t.resolution - pose.y;
      const auto range = static_cast<float>(std::hypot(cx, cy));
      if (range > reach) continue;
      const double bearing = wrap_angle(std::atan2(cy, cx) - pose.yaw);
      const int bin = scan.bin_of(bearing);
      if (bin < 0 || range > out.reach_m[bin] + half_cell) continue;
      out.visible.push_back(VisibleCell{Cell{r, c}, range, static_cast<float>(bearing), range < out.reach_m[bin] - half_cell});
    }
  return out;
}

TEST(ViewScan, SameViewAsTheDirectComputation) {
  testing::SyntheticWorld world{8.0};
  world.add_box(testing::Box{0, 4.0, 3.0, 4.1, 2.5});
  world.add_box(testing::Box{5.0, 0, 5.1, 3.0, 2.5});
  world.add_box(testing::Box{2.0, 1.0, 2.6, 1.5, 0.7});  // a table
  world.add_box(testing::Box{6.0, 5.0, 6.4, 5.4, 0.4});  // below the obstacle band's top
  const CameraModel camera = testing::test_camera(640, 480);
  MapConfig config;
  config.depth_stride = 4;
  const GridTransform transform{0, 0, 0.05};
  int cells = 0;
  for (int k = 0; k < 24; ++k) {
    const Pose3 pose{1.0 + 0.25 * (k % 13), 0.7 + 0.3 * (k % 7), 0, -3.0 + 0.27 * k};
    const auto depth = world.render_depth(camera, pose);
    const ViewScan scan = scan_depth(camera, depth, pose, config);
    const std::vector<VisibleCell> visible = visible_cells(scan, transform, 160, 160);
    const ReferenceView want = reference_view(camera, depth, pose, config, scan, transform, 160, 160);
    ASSERT_EQ(scan.reach_m, want.reach_m) << "pose " << k;
    ASSERT_TRUE(same_obstacle_points(scan.obstacle_xy, want.obstacle_xy)) << "pose " << k;
    ASSERT_EQ(visible.size(), want.visible.size()) << "pose " << k;
    for (size_t i = 0; i < visible.size(); ++i) {
      const VisibleCell &a = visible[i], &b = want.visible[i];
      ASSERT_TRUE(a.cell == b.cell && a.range_m == b.range_m && a.bearing_rad == b.bearing_rad && a.free == b.free)
          << "pose " << k << " cell " << i;
    }
    cells += static_cast<int>(visible.size());
  }
  EXPECT_GT(cells, 10000);
  // Random depth, where a bin's farthest return and nearest obstacle move sample by sample
  // (half of the frames with no obstacle band, so that the reach is the farthest return).
  uint32_t state = 5;
  for (int k = 0; k < 6; ++k) {
    if (k == 3) config.obstacle_min_height_m = config.obstacle_max_height_m = 100;
    std::vector<uint16_t> depth(static_cast<size_t>(camera.width) * camera.height);
    for (uint16_t& mm : depth) {
      state = state * 1664525u + 1013904223u;
      mm = static_cast<uint16_t>(400 + (state >> 8) % 4700);
    }
    const Pose3 pose{4.0, 4.0, 0, 0.4 * k};
    const ViewScan scan = scan_depth(camera, depth, pose, config);
    ASSERT_EQ(scan.reach_m, reference_view(camera, depth, pose, config, scan, transform, 160, 160).reach_m) << k;
  }
}

// An untilted camera's samples take their column's bin, and a sample with its column's last
// depth that sample's point, bin and range (scan_depth's shortcuts): the same view as the direct
// computation at every stride (odd ones, and 1, whose columns lie on the bins' edges),
// from the nearest depth a sample can have to the farthest, far from the origin and near it, and
// with a camera whose centre is off the image's (columns at the field of view's edge). A tilted
// camera takes no shortcut; it is checked too, and one view is scanned twice into one ViewScan.
TEST(ViewScan, ColumnBinsOfAnUntiltedCameraAreTheDirectComputations) {
  uint32_t state = 11;
  const auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return state >> 8;
  };
  const GridTransform transform{0, 0, 0.05};
  ViewScan reused;
  int frames = 0;
  for (const int stride : {1, 2, 3, 4, 5, 8}) {
    for (const double tilt : {0.0, 0.0, -0.3}) {
      CameraModel camera = testing::test_camera(stride == 1 ? 160 : 320, stride == 1 ? 120 : 240);
      camera.tilt_rad = tilt;
      camera.min_depth_m = stride % 2 ? 0.0 : 0.1;
      if (stride == 5) camera.cx += 7.3;  // columns beyond the field of view on one side
      MapConfig config;
      config.depth_stride = stride;
      config.obstacle_min_height_m = -100;  // every sample an obstacle point: all of them compared
      std::vector<uint16_t> depth(static_cast<size_t>(camera.width) * camera.height);
      for (uint16_t& mm : depth) mm = static_cast<uint16_t>(next() % 3 ? 1 + next() % 5200 : 1 + next() % 20);
      // Runs of one depth down a column, as a wall gives (scan_depth reuses a column's last sample).
      const size_t row_step = static_cast<size_t>(stride) * camera.width;
      for (size_t i = row_step; i < depth.size(); ++i)
        if (next() % 4 != 0) depth[i] = depth[i - row_step];
      const double far = stride == 3 ? 2.5e5 : 30.0;
      const Pose3 pose{far * ((next() % 2001) / 1000.0 - 1), far * ((next() % 2001) / 1000.0 - 1), 0,
                       (next() % 6284) / 1000.0 - M_PI};
      const ViewScan scan = scan_depth(camera, depth, pose, config);
      const ReferenceView want = reference_view(camera, depth, pose, config, scan, transform, 0, 0);
      ASSERT_EQ(scan.reach_m, want.reach_m) << "stride " << stride << " tilt " << tilt;
      ASSERT_TRUE(same_obstacle_points(scan.obstacle_xy, want.obstacle_xy)) << "stride " << stride << " tilt " << tilt;
      scan_depth(camera, depth, pose, config, reused);
      scan_depth(camera, depth, pose, config, reused);
      ASSERT_EQ(reused.reach_m, want.reach_m) << "stride " << stride << " tilt " << tilt;
      ASSERT_EQ(reused.obstacle_xy, scan.obstacle_xy) << "stride " << stride << " tilt " << tilt;
      ++frames;
    }
  }
  EXPECT_EQ(frames, 18);
}

// float_length against float(hypot), which it replaced: random lengths from millimetres to tens
// of metres (the view's ranges), and lengths within ±100 ulps of midpoints between two floats,
// where the square root alone could round the other way and the hypot is taken.
TEST(ViewScan, FloatLengthIsTheFloatOfHypot) {
  std::mt19937_64 rng(16);
  std::uniform_real_distribution<double> coordinate(-40.0, 40.0), scale(-3.0, 1.0);
  for (int i = 0; i < 2000000; ++i) {
    const double s = std::pow(10.0, scale(rng)) / 40.0;
    const double a = coordinate(rng) * s, b = coordinate(rng) * s;
    ASSERT_EQ(float_length(a * a + b * b, a, b), static_cast<float>(std::hypot(a, b))) << a << " " << b;
  }
  std::uniform_real_distribution<float> length(0.01f, 60.0f);
  std::uniform_real_distribution<double> angle(0.0, 2 * M_PI);
  for (int i = 0; i < 20000; ++i) {
    const float f = length(rng);
    const double midpoint = (static_cast<double>(f) + static_cast<double>(std::nextafter(f, 100.0f))) / 2;
    double x = midpoint;
    for (int k = 0; k < 100; ++k) x = std::nextafter(x, 0.0);
    for (int k = -100; k <= 100; ++k, x = std::nextafter(x, 100.0)) {
      const double t = angle(rng);
      for (const auto& [a, b] : {std::pair{x, 0.0}, std::pair{x * std::cos(t), x * std::sin(t)}})
        ASSERT_EQ(float_length(a * a + b * b, a, b), static_cast<float>(std::hypot(a, b))) << a << " " << b;
    }
  }
  EXPECT_EQ(float_length(0.0, 0.0, 0.0), 0.0f);
}

// A small grid (calloc'd): zero and other fills, a deep copy, a move that leaves it empty.
TEST(Grid, FillsCopiesAndMovesItsCells) {
  Grid<FusedValue> zero(300, 400, FusedValue{});
  EXPECT_EQ(zero[(Cell{299, 399})].confidence, 0.0f);
  Grid<uint16_t> seven(3, 5, 7);
  EXPECT_EQ(seven[(Cell{2, 4})], 7);
  seven[Cell{1, 1}] = 9;
  Grid<uint16_t> copy = seven;
  copy[Cell{1, 1}] = 3;
  EXPECT_EQ(seven[(Cell{1, 1})], 9);
  EXPECT_EQ(copy[(Cell{0, 0})], 7);
  Grid<uint16_t> moved = std::move(copy);
  EXPECT_EQ(moved[(Cell{1, 1})], 3);
  EXPECT_EQ(copy.rows(), 0);  // NOLINT(bugprone-use-after-move): the moved-from grid is empty
  copy = seven;
  EXPECT_EQ(copy[(Cell{1, 1})], 9);
}

// A floor-sized grid in a mapping of its own, made again after one was freed (as each new
// episode's floors are): zero, or the fill, everywhere; copied and assigned across kinds.
TEST(Grid, FloorSizedGridsAreZeroEveryTime) {
  for (int episode = 0; episode < 3; ++episode) {
    Grid<int32_t> slots(1200, 1200, 0);
    for (int r = 0; r < 1200; r += 7)
      for (int c = 0; c < 1200; c += 13) ASSERT_EQ(slots[(Cell{r, c})], 0) << episode;
    slots[Cell{1199, 1199}] = episode + 1;
    Grid<float> values(1200, 1200, -1.0f);
    EXPECT_EQ(values[(Cell{600, 0})], -1.0f);
    Grid<int32_t> copy = slots;
    EXPECT_EQ(copy[(Cell{1199, 1199})], episode + 1);
    Grid<int32_t> small(2, 2, 5);
    small = std::move(copy);  // a calloc'd grid takes the mapped one's storage, and frees its own
    EXPECT_EQ(small[(Cell{1199, 1199})], episode + 1);
    EXPECT_EQ(small[(Cell{0, 0})], 0);
  }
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
