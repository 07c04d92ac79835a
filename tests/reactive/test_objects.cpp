#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <tuple>

#include "fsnav/reactive_base/detection.hpp"
#include "fsnav/reactive_base/mask.hpp"
#include "fsnav/reactive_base/object_map.hpp"
#include "fsnav/reactive_base/view_scan.hpp"
#include "synthetic_world.hpp"

namespace fsnav::reactive_base {
namespace {


std::vector<Eigen::Vector3d> blob(double x, double y, int n = 10) {
  std::vector<Eigen::Vector3d> points;
  for (int i = 0; i < n; ++i) points.emplace_back(x + 0.02 * i, y, 0.4);
  return points;
}

TEST(ObjectMap, ClustersPerInstanceAndConfirmsWithSupport) {
  ObjectConfig config;
  config.min_support = 2;
  ObjectMap map(config);
  map.add_detection(blob(1.0, 1.0), 0.8f);
  ASSERT_EQ(map.instances().size(), 1u);
  EXPECT_FALSE(map.instances()[0].confirmed);
  EXPECT_EQ(map.nearest_confirmed(0, 0), nullptr);
  map.add_detection(blob(1.1, 1.05), 0.7f);  // the same chair from another frame
  map.add_detection(blob(5.0, 5.0), 0.9f);   // another instance
  ASSERT_EQ(map.instances().size(), 2u);
  const ObjectInstance* near = map.nearest_confirmed(0, 0);
  ASSERT_NE(near, nullptr);
  EXPECT_EQ(near->support, 2);
  EXPECT_NEAR(near->centroid.x(), 1.14, 0.02);
  EXPECT_NEAR(near->distance_to(1.0, 0.0), 1.0, 1e-9);
}

TEST(ObjectMap, AnObjectSeenAtEveryStepStaysCheapToCluster) {
  ObjectConfig config;
  config.min_support = 2;
  ObjectMap map(config);
  for (int k = 0; k < 2000; ++k) map.add_detection(blob(2.0 + 0.001 * (k % 7), 3.0), 0.6f + 0.0001f * (k % 10));
  ASSERT_EQ(map.instances().size(), 1u);
  EXPECT_EQ(map.instances()[0].support, 2000);
  EXPECT_EQ(map.point_count(), 20000u);
  EXPECT_LE(map.voxel_count(), 4u) << "points of one small object must share voxels";
  EXPECT_NEAR(map.instances()[0].centroid.x(), 2.09 + 0.003, 0.01);
  EXPECT_FLOAT_EQ(map.instances()[0].best_score, 0.6009f);
}

// An instance detected in few of the frames that showed it clearly is not confirmed: a
// look-alike, or an object a false detection fell on twice.
TEST(ObjectMap, AnInstanceDetectedInFewOfItsClearViewsIsNotConfirmed) {
  ObjectConfig config;
  config.min_support = 2;
  config.min_detection_ratio = 0.25;
  ObjectMap map(config);
  const auto shows_everything = [](const Eigen::Vector3d&) { return true; };
  const auto shows_nothing = [](const Eigen::Vector3d&) { return false; };
  map.add_detection(blob(1.0, 1.0), 0.5f);
  for (int frame = 0; frame < 10; ++frame) map.count_views(shows_everything);
  map.add_detection(blob(1.05, 1.0), 0.5f);
  ASSERT_EQ(map.instances().size(), 1u);
  EXPECT_EQ(map.instances()[0].support, 2);
  EXPECT_EQ(map.instances()[0].views, 11);
  EXPECT_FALSE(map.instances()[0].confirmed) << "detected in 2 of 11 clear views";
  // Frames that do not show it (behind the robot, beyond the range, occluded) are no evidence.
  for (int frame = 0; frame < 50; ++frame) map.count_views(shows_nothing);
  EXPECT_EQ(map.instances()[0].views, 11);
  map.add_detection(blob(1.1, 1.0), 0.5f);
  EXPECT_TRUE(map.instances()[0].confirmed) << "3 of 11 clear views";
  for (int frame = 0; frame < 2; ++frame) map.count_views(shows_everything);
  EXPECT_FALSE(map.instances()[0].confirmed) << "3 of 13: a count of views lowers the ratio again";
}

TEST(ObjectMap, ARealObjectIsConfirmedAsSoonAsTwoViewsDetectIt) {
  ObjectConfig config;
  config.min_support = 2;
  config.min_detection_ratio = 0.25;
  ObjectMap map(config);
  map.add_detection(blob(1.0, 1.0), 0.8f);
  map.count_views([](const Eigen::Vector3d&) { return true; });
  map.add_detection(blob(1.02, 1.0), 0.8f);
  ASSERT_EQ(map.instances().size(), 1u);
  EXPECT_TRUE(map.instances()[0].confirmed);
}

// project() inverts back_project(); a point behind a nearer surface, or outside the range or
// the image, is not in a clear view.
TEST(ClearView, ProjectionInvertsBackProjectionAndOcclusionHides) {
  CameraModel cam = testing::test_camera();
  cam.tilt_rad = -0.2;
  const Pose3 pose{1.0, 2.0, 0, 0.7};
  const Eigen::Vector3d p = back_project(cam, pose, 40.5, 70.5, 2.5);
  const auto at = project(cam, pose, p);
  ASSERT_TRUE(at.has_value());
  EXPECT_NEAR(at->u, 40.5, 1e-9);
  EXPECT_NEAR(at->v, 70.5, 1e-9);
  EXPECT_NEAR(at->depth_m, 2.5, 1e-9);
  std::vector<uint16_t> depth(static_cast<size_t>(cam.width) * cam.height, 2500);
  EXPECT_TRUE(in_clear_view(cam, pose, depth, p, 3.0, 0.3));
  EXPECT_FALSE(in_clear_view(cam, pose, depth, p, 2.0, 0.3)) << "beyond the evidence range";
  std::fill(depth.begin(), depth.end(), 1800);
  EXPECT_FALSE(in_clear_view(cam, pose, depth, p, 3.0, 0.3)) << "a surface 0.7 m in front hides it";
  std::fill(depth.begin(), depth.end(), 0);
  EXPECT_TRUE(in_clear_view(cam, pose, depth, p, 3.0, 0.3)) << "no return: nothing in front within the range";
  const Eigen::Vector3d behind{pose.x - 2 * std::cos(pose.yaw), pose.y - 2 * std::sin(pose.yaw), 0.5};
  EXPECT_FALSE(project(cam, pose, behind).has_value());
  const Eigen::Vector3d at_edge = back_project(cam, pose, 2.0, 60.0, 2.5);
  EXPECT_FALSE(in_clear_view(cam, pose, depth, at_edge, 3.0, 0.3)) << "cut off at the image's edge";
}

// The goal's points as the base takes them (depth band 0.4 m, 0.1 m above the floor), seen from
// `pose` in a 10 m world holding only `goal`; empty when the goal is not detected.
std::vector<Eigen::Vector3d> goal_points(const std::string& category, const testing::Box& goal, const Pose3& pose) {
  testing::SyntheticWorld world(10.0);
  world.set_goal(category, goal);
  const CameraModel cam = testing::test_camera();
  const auto depth = world.render_depth(cam, pose);
  const auto detection = world.detect_goal(cam, pose, depth);
  if (!detection) return {};
  EXPECT_EQ(validate_detection(*detection, cam), "");
  ObjectConfig objects;
  objects.depth_band_m = 0.4;
  objects.min_point_height_m = 0.1;
  return detection_points(*detection, cam, pose, depth, objects);
}

TEST(Detection, BoxPixelsBackProjectToTheObject) {
  const auto points = goal_points("chair", testing::Box{5.0, 4.8, 5.4, 5.2, 0.8}, Pose3{3.0, 5.0, 0, 0});
  ASSERT_FALSE(points.empty()) << "the goal was not detected, or its box held no depth";
  // Front face and top of the box, nothing of the floor or the wall behind.
  for (const auto& p : points) {
    EXPECT_GE(p.x(), 4.95);
    EXPECT_LE(p.x(), 5.45);
    EXPECT_NEAR(p.y(), 5.0, 0.25);
    EXPECT_GT(p.z(), 0.05);
    EXPECT_LT(p.z(), 0.85);
  }
}

// A bed seen corner-on: its box's lower corners are floor beside the bed, at about the bed's
// depth. Points of the floor would put the instance's nearest point up to the depth band in
// front of the bed, and the robot would stop that much short of it.
TEST(Detection, FloorInsideALowWideObjectsBoxIsNotTheObject) {
  const testing::Box bed{5.0, 4.0, 7.0, 5.6, 0.5};
  const auto points = goal_points("bed", bed, Pose3{3.2, 2.0, 0, M_PI / 4});
  ASSERT_FALSE(points.empty()) << "the goal was not detected, or its box held no depth";
  for (const auto& p : points) {
    EXPECT_GT(p.z(), 0.05) << "a floor point at (" << p.x() << ", " << p.y() << ")";
    EXPECT_GE(p.x(), bed.x0 - 0.1);
    EXPECT_LE(p.x(), bed.x1 + 0.1);
    EXPECT_GE(p.y(), bed.y0 - 0.1);
    EXPECT_LE(p.y(), bed.y1 + 0.1);
  }
}

TEST(Detection, MalformedDetectionsAreNamed) {
  const CameraModel cam = testing::test_camera();
  DetectionInput d{"chair", 0.9f, BoxPx{10, 10, 20, 20}, 0};
  EXPECT_EQ(validate_detection(d, cam), "");
  d.box = BoxPx{150, 10, 170, 20};
  EXPECT_NE(validate_detection(d, cam).find("outside the 160x120 image"), std::string::npos);
  d.box = BoxPx{20, 10, 10, 20};
  EXPECT_NE(validate_detection(d, cam).find("empty"), std::string::npos);
  d = DetectionInput{"", 0.9f, BoxPx{10, 10, 20, 20}, 0};
  EXPECT_NE(validate_detection(d, cam).find("category"), std::string::npos);
  d = DetectionInput{"chair", 1.5f, BoxPx{10, 10, 20, 20}, 0};
  EXPECT_NE(validate_detection(d, cam).find("score"), std::string::npos);
  d = DetectionInput{"chair", 0.5f, BoxPx{10, 10, 20, 20}, NAN};
  EXPECT_NE(validate_detection(d, cam).find("depth"), std::string::npos);
}

// A 10x4 box; the mask's rows as text, '#' inside.
std::vector<uint32_t> mask_of(const std::vector<std::string>& rows) {
  std::vector<uint8_t> inside;
  for (const auto& row : rows)
    for (char c : row) inside.push_back(c == '#');
  return testing::encode_mask(inside);
}

TEST(DetectionMask, RunsAreReadRowMajorWithinTheBox) {
  const auto runs = mask_of({"..........", "...####...", "...#######", "##........"});
  EXPECT_EQ(validate_mask(runs, 10, 4), "");
  EXPECT_EQ(mask_pixels(runs), 13u);
  std::vector<std::tuple<int, int, int>> spans;
  for_each_mask_span(runs, 10, [&](int row, int b, int e) { spans.emplace_back(row, b, e); });
  // The run that wraps from row 2 into row 3 is split at the row's end.
  const std::vector<std::tuple<int, int, int>> expected{{1, 3, 7}, {2, 3, 10}, {3, 0, 2}};
  EXPECT_EQ(spans, expected);
  const auto from_first = mask_of({"##########", "..........", "..........", ".........."});
  EXPECT_EQ(from_first.front(), 0u) << "a mask that starts at the box's first pixel opens with an empty run";
  EXPECT_EQ(validate_mask(from_first, 10, 4), "");
}

// Each class of malformed mask is refused with its own reason, and the detection with it.
TEST(DetectionMask, MalformedMasksAreRefusedWithANamedReason) {
  const CameraModel cam = testing::test_camera();
  DetectionInput d{"chair", 0.9f, BoxPx{10, 10, 20, 14}, 0, mask_of({"..........", "...####...", "..........", ".........."})};
  EXPECT_EQ(validate_detection(d, cam), "");

  DetectionInput short_runs = d;
  short_runs.mask_runs.back() -= 1;
  EXPECT_NE(validate_detection(short_runs, cam).find("mask runs cover 39 pixels, the 10x4 box has 40"), std::string::npos)
      << validate_detection(short_runs, cam);
  DetectionInput long_runs = d;
  long_runs.mask_runs.push_back(5);
  EXPECT_NE(validate_detection(long_runs, cam).find("cover 45 pixels"), std::string::npos);

  DetectionInput empty_run = d;
  empty_run.mask_runs = {13, 0, 4, 23};
  EXPECT_NE(validate_detection(empty_run, cam).find("mask run 1 is empty"), std::string::npos)
      << validate_detection(empty_run, cam);

  DetectionInput too_many = d;
  too_many.box = BoxPx{0, 0, 160, 120};
  too_many.mask_runs.assign(kMaxMaskRuns + 1, 1);
  too_many.mask_runs.back() = 160 * 120 - static_cast<uint32_t>(kMaxMaskRuns);
  EXPECT_NE(validate_detection(too_many, cam).find("mask has 4097 runs, more than the 4096 allowed"), std::string::npos)
      << validate_detection(too_many, cam);

  DetectionInput outside = d;
  outside.box = BoxPx{155, 10, 165, 14};  // the mask fits the box, the box does not fit the image
  EXPECT_NE(validate_detection(outside, cam).find("outside the 160x120 image"), std::string::npos);
}

// A box over an object at 3 m (rows above `front_from`) and what stands before it at `front_mm`
// (the rows below), with a mask of the box's rows above `mask_to`.
struct ObjectBehindOccluder {
  CameraModel cam = testing::test_camera();
  BoxPx box{60, 20, 100, 60};
  std::vector<uint16_t> depth;
  std::vector<uint8_t> inside;
  ObjectBehindOccluder(int front_from, uint16_t front_mm, int mask_to)
      : depth(static_cast<size_t>(cam.width) * cam.height, 0) {
    for (int v = box.y0; v < box.y1; ++v)
      for (int u = box.x0; u < box.x1; ++u) {
        depth[static_cast<size_t>(v) * cam.width + u] = v < front_from ? 3000 : front_mm;
        inside.push_back(v < mask_to);
      }
  }
};

// Only the mask's pixels become points: a box over an object and what stands before it.
TEST(DetectionMask, OnlyMaskPixelsBackProject) {
  const ObjectBehindOccluder scene(35, 2000, 35);
  ObjectConfig objects;
  objects.min_point_height_m = 0.0;
  DetectionInput d{"chair", 0.9f, scene.box, 0, testing::encode_mask(scene.inside)};
  const Pose3 pose{0, 0, 0, 0};
  const auto masked = detection_points(d, scene.cam, pose, scene.depth, objects);
  ASSERT_FALSE(masked.empty());
  for (const auto& p : masked) EXPECT_NEAR(p.x(), 3.0, 1e-6) << "a point of the near surface";
  d.mask_runs.clear();  // no segmenter: the scene.box's scene.depth band around its median, the occluder's scene.depth
  const auto boxed = detection_points(d, scene.cam, pose, scene.depth, objects);
  EXPECT_TRUE(std::any_of(boxed.begin(), boxed.end(), [](const auto& p) { return std::abs(p.x() - 2.0) < 1e-6; }));
}

// Erosion by a (2 px + 1)-square; the box's border does not erode.
TEST(DetectionMask, ErosionDropsTheMasksEdgeButNotTheBoxBorder) {
  const auto runs = mask_of({"..........", ".########.", ".########.", ".########."});
  const std::vector<uint8_t> inside = decode_mask(runs, 10, 4);
  EXPECT_EQ(std::count(inside.begin(), inside.end(), uint8_t{1}), 24);
  const std::vector<uint8_t> eroded = erode_mask(inside, 10, 4, 1);
  std::string rows;
  for (size_t i = 0; i < eroded.size(); ++i) rows += eroded[i] ? '#' : '.';
  EXPECT_EQ(rows, std::string("..........") + ".........." + "..######.." + "..######..")
      << "row 0 is outside, so row 1 erodes; the box's last row is its border, so row 3 stays";
  EXPECT_EQ(erode_mask(inside, 10, 4, 0), inside);
  const std::vector<uint8_t> gone = erode_mask(inside, 10, 4, 3);
  EXPECT_EQ(std::count(gone.begin(), gone.end(), uint8_t{1}), 0);
}

// Erosion against its definition, pixel by pixel, on random masks of many shapes and radii.
TEST(DetectionMask, ErosionIsTheClippedSquaresMinimum) {
  uint32_t state = 99;
  const auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return state >> 8;
  };
  for (int trial = 0; trial < 300; ++trial) {
    const int width = 1 + static_cast<int>(next() % (trial < 200 ? 40 : 90)), height = 1 + static_cast<int>(next() % 40);
    const int px = static_cast<int>(next() % (trial < 200 ? 6 : 50));
    const uint32_t holes = 1 + next() % 12;  // one pixel in `holes` is outside
    std::vector<uint8_t> inside(static_cast<size_t>(width) * height);
    for (uint8_t& p : inside) p = next() % holes != 0;
    const std::vector<uint8_t> eroded = erode_mask(inside, width, height, px);
    for (int r = 0; r < height; ++r)
      for (int c = 0; c < width; ++c) {
        bool all = true;
        for (int rr = std::max(0, r - px); rr <= std::min(height - 1, r + px); ++rr)
          for (int cc = std::max(0, c - px); cc <= std::min(width - 1, c + px); ++cc)
            all = all && inside[static_cast<size_t>(rr) * width + cc];
        ASSERT_EQ(eroded[static_cast<size_t>(r) * width + c], all ? 1 : 0)
            << width << "x" << height << " px " << px << " at " << r << "," << c;
      }
  }
}

// The segmenter's boundary error lets a strip of what stands in front into the mask. That strip
// is not the object: only the object's surface becomes points.
TEST(DetectionMask, AStripOfTheOccluderInTheMaskIsNotTheObject) {
  // Rows 20..39 show the object at 3 m, rows 40..59 a table before it at 2.3 m; the mask's lower
  // edge is 12 rows into the table.
  const ObjectBehindOccluder scene(40, 2300, 52);
  ObjectConfig objects;
  objects.min_point_height_m = 0.0;
  const DetectionInput d{"chair", 0.9f, scene.box, 0, testing::encode_mask(scene.inside)};
  const auto points = detection_points(d, scene.cam, Pose3{0, 0, 0, 0}, scene.depth, objects);
  ASSERT_FALSE(points.empty());
  for (const auto& p : points) EXPECT_NEAR(p.x(), 3.0, 1e-6) << "a point of the table in front";
}

// A mask of a small or distant object that the erosion would empty is used whole.
TEST(DetectionMask, AMaskTheErosionWouldEmptyIsUsedWhole) {
  const CameraModel cam = testing::test_camera();
  std::vector<uint16_t> depth(static_cast<size_t>(cam.width) * cam.height, 4000);
  const BoxPx box{70, 50, 76, 56};
  ObjectConfig objects;
  objects.min_point_height_m = 0.0;
  const DetectionInput d{"plant", 0.8f, box, 0, testing::encode_mask(std::vector<uint8_t>(36, 1))};
  EXPECT_FALSE(detection_points(d, cam, Pose3{0, 0, 0, 0}, depth, objects).empty());
}

// A mask's points against the direct computation they replaced (erosion by window counts,
// std::count, and union-find with parent[root(i)] = root(j) for every pair within the
// tolerance): random blobs and speckle over random depth, of every box size to 200 px, erosion
// 0 to 9 px, tolerances that split the points into ties of equal clusters and ones that don't.
struct ReferenceMaskPoints {
  static std::vector<uint8_t> erode(const std::vector<uint8_t>& inside, int width, int height, int px) {
    if (px <= 0) return inside;
    std::vector<uint8_t> out(inside.size());
    for (int r = 0; r < height; ++r)
      for (int c = 0; c < width; ++c) {
        bool all = true;
        for (int rr = std::max(0, r - px); rr <= std::min(height - 1, r + px) && all; ++rr)
          for (int cc = std::max(0, c - px); cc <= std::min(width - 1, c + px) && all; ++cc)
            all = inside[static_cast<size_t>(rr) * width + cc] != 0;
        out[static_cast<size_t>(r) * width + c] = all;
      }
    return out;
  }
  static std::vector<std::pair<int, int>> samples(const BoxPx& b, const std::vector<uint8_t>& inside,
                                                  const CameraModel& cam, const std::vector<uint16_t>& depth) {
    const int width = b.x1 - b.x0, height = b.y1 - b.y0;
    const auto pixels = static_cast<double>(std::count(inside.begin(), inside.end(), uint8_t{1}));
    const int step = std::max(1, static_cast<int>(std::sqrt(pixels) / 12));
    std::vector<std::pair<int, int>> out;
    for (int row = 0; row < height; row += step)
      for (int x = 0; x < width; x += step) {
        if (!inside[static_cast<size_t>(row) * width + x]) continue;
        const uint16_t mm = depth[static_cast<size_t>(b.y0 + row) * cam.width + b.x0 + x];
        const double d = mm * 0.001;
        if (!(mm == 0 || d < cam.min_depth_m || d > cam.max_depth_m)) out.emplace_back(b.x0 + x, b.y0 + row);
      }
    return out;
  }
  static std::vector<Eigen::Vector3d> points(const DetectionInput& d, const CameraModel& cam, const Pose3& pose,
                                             const std::vector<uint16_t>& depth, const ObjectConfig& objects) {
    const BoxPx& b = d.box;
    const std::vector<uint8_t> whole = decode_mask(d.mask_runs, b.x1 - b.x0, b.y1 - b.y0);
    auto at = samples(b, erode(whole, b.x1 - b.x0, b.y1 - b.y0, objects.mask_erosion_px), cam, depth);
    if (at.empty()) at = samples(b, whole, cam, depth);
    std::vector<Eigen::Vector3d> pts;
    for (const auto& [u, v] : at) {
      const Eigen::Vector3d p = back_project(cam, pose, u, v, depth[static_cast<size_t>(v) * cam.width + u] * 0.001);
      if (p.z() >= objects.min_point_height_m) pts.push_back(p);
    }
    std::vector<size_t> parent(pts.size());
    std::iota(parent.begin(), parent.end(), size_t{0});
    const auto root = [&](size_t i) {
      while (parent[i] != i) i = parent[i] = parent[parent[i]];
      return i;
    };
    const double tolerance_sq = objects.mask_cluster_m * objects.mask_cluster_m;
    for (size_t i = 0; i < pts.size(); ++i)
      for (size_t j = i + 1; j < pts.size(); ++j)
        if ((pts[i] - pts[j]).squaredNorm() <= tolerance_sq) parent[root(i)] = root(j);
    std::vector<size_t> members(pts.size(), 0);
    for (size_t i = 0; i < pts.size(); ++i) ++members[root(i)];
    std::vector<Eigen::Vector3d> cluster;
    if (pts.empty()) return cluster;
    const auto largest = static_cast<size_t>(std::max_element(members.begin(), members.end()) - members.begin());
    for (size_t i = 0; i < pts.size(); ++i)
      if (root(i) == largest) cluster.push_back(pts[i]);
    return cluster;
  }
};

TEST(DetectionMask, MaskPointsAreTheDirectComputations) {
  const CameraModel cam = testing::test_camera(320, 240);
  uint32_t state = 7;
  const auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return state >> 8;
  };
  int nonempty = 0;
  for (int trial = 0; trial < 160; ++trial) {
    std::vector<uint16_t> depth(static_cast<size_t>(cam.width) * cam.height);
    const int layers = 1 + static_cast<int>(next() % 4);  // a few surfaces: clusters, some of them ties
    for (uint16_t& mm : depth) mm = static_cast<uint16_t>(next() % 9 == 0 ? 0 : 800 + 700 * (next() % layers) + next() % 30);
    const int w = 1 + static_cast<int>(next() % 200), h = 1 + static_cast<int>(next() % 200);
    const int x0 = static_cast<int>(next() % (cam.width - std::min(w, cam.width - 1))),
              y0 = static_cast<int>(next() % (cam.height - std::min(h, cam.height - 1)));
    const BoxPx box{x0, y0, std::min(cam.width, x0 + w), std::min(cam.height, y0 + h)};
    const int bw = box.x1 - box.x0, bh = box.y1 - box.y0;
    std::vector<uint8_t> inside(static_cast<size_t>(bw) * bh);
    const double cx = bw * (next() % 100) / 100.0, cy = bh * (next() % 100) / 100.0;
    const double radius = std::max(bw, bh) * (0.2 + (next() % 100) / 100.0);
    const uint32_t speckle = 3 + next() % 40;
    for (int r = 0; r < bh; ++r)
      for (int c = 0; c < bw; ++c)
        inside[static_cast<size_t>(r) * bw + c] = std::hypot(c - cx, r - cy) < radius && next() % speckle != 0;
    if (std::count(inside.begin(), inside.end(), uint8_t{1}) == 0) inside[0] = 1;
    ObjectConfig objects;
    objects.min_point_height_m = trial % 2 ? 0.0 : -INFINITY;
    objects.mask_erosion_px = static_cast<int>(next() % 10);
    objects.mask_cluster_m = (trial % 3 == 0) ? 0.05 : 0.1 + 0.1 * (next() % 4);
    const DetectionInput d{"chair", 0.9f, box, 0, testing::encode_mask(inside)};
    const Pose3 pose{0.3 * (next() % 10), 0.2 * (next() % 10), 0, 0.1 * (next() % 60)};
    const auto got = detection_points(d, cam, pose, depth, objects);
    const auto want = ReferenceMaskPoints::points(d, cam, pose, depth, objects);
    ASSERT_EQ(got.size(), want.size()) << "trial " << trial;
    for (size_t i = 0; i < got.size(); ++i) ASSERT_TRUE(got[i] == want[i]) << "trial " << trial << " point " << i;
    nonempty += !got.empty();
  }
  EXPECT_GT(nonempty, 120);
}

}  // namespace
}  // namespace fsnav::reactive_base
