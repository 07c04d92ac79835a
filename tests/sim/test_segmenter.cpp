// The simulated segmenter: its boundary error reproduces MobileSAM's published box-prompted
// mIoU per object size (config/perception.yaml, docs/sim.md), leaks stay along the boundary
// with a touching object, thin parts are dropped, masks encode validly and replay exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "fsnav/sim_bridge/perception.hpp"
#include "fsnav/sim_bridge/segmenter.hpp"

using namespace fsnav::sim_bridge;
namespace building = fsnav::building;

namespace {

SegmenterParams shipped() {
  return load_perception_params(fsnav::Config::load(std::string(FSNAV_SOURCE_DIR) + "/config/perception.yaml"))
      .segmenter;
}

Frame blank_frame() {
  Frame f;
  f.rgb = fsnav::make_image(640, 480);
  f.instance.assign(640 * 480, kPixelWall);
  return f;
}

void paint(Frame& f, int32_t id, int x0, int y0, int x1, int y1) {  // inclusive
  for (int y = y0; y <= y1; ++y)
    for (int x = x0; x <= x1; ++x) f.instance[static_cast<size_t>(y) * 640 + x] = id;
}

SimDetection detection_of(int object, int x0, int y0, int x1, int y1) {
  SimDetection d;
  d.category = "chair";
  d.object = object;
  d.x0 = x0, d.y0 = y0, d.x1 = x1, d.y1 = y1;
  return d;
}

// The mask as inside flags over the box; checks the encoding on the way.
std::vector<uint8_t> decode(const std::vector<uint32_t>& runs, int width, int height) {
  std::vector<uint8_t> inside;
  uint64_t sum = 0;
  for (size_t i = 0; i < runs.size(); ++i) {
    EXPECT_TRUE(i == 0 || runs[i] > 0) << "run " << i << " is empty";
    inside.insert(inside.end(), runs[i], static_cast<uint8_t>(i % 2));
    sum += runs[i];
  }
  EXPECT_EQ(sum, static_cast<uint64_t>(width) * height);
  EXPECT_LE(runs.size(), kMaxMaskRuns);
  return inside;
}

// Mean IoU with the truth of a lone square instance of `side` px over many masks.
double mean_iou(const Segmenter& segmenter, int side, int draws) {
  Frame f = blank_frame();
  const int x0 = 320 - side / 2, y0 = 240 - side / 2;
  paint(f, 0, x0, y0, x0 + side - 1, y0 + side - 1);
  const SimDetection d = detection_of(0, x0, y0, x0 + side - 1, y0 + side - 1);
  Rng rng(21);
  double sum = 0;
  for (int i = 0; i < draws; ++i) {
    const auto inside = decode(segmenter.segment(f, d, rng), side, side);
    double hits = 0;  // the box is the instance: IoU = inside pixels / box pixels
    for (uint8_t v : inside) hits += v;
    sum += hits / (side * side);
  }
  return sum / draws;
}

// MobileSAM, COCO val2017, box prompts: mIoU 65.8 small, 75.9 medium, 80.4 large
// (mit-han-lab/efficientvit README). COCO's small/medium/large split at 32² and 96² px; the
// sides here are typical of each class. The whole gap is boundary error here (no neighbours).
TEST(SimSegmenter, BoundaryErrorReproducesMobileSamMiouPerSize) {
  const Segmenter segmenter(shipped());
  EXPECT_NEAR(mean_iou(segmenter, 22, 400), 0.658, 0.03);
  EXPECT_NEAR(mean_iou(segmenter, 64, 200), 0.759, 0.03);
  EXPECT_NEAR(mean_iou(segmenter, 150, 60), 0.804, 0.03);
}

// A chair (object 0) above a table (object 1) that hides its lower part; the box covers both.
struct ChairOverTable {
  Frame frame = blank_frame();
  SimDetection chair = detection_of(0, 300, 100, 379, 259);
  ChairOverTable() {
    paint(frame, 0, 300, 100, 379, 199);  // the visible part of the chair
    paint(frame, 1, 280, 200, 399, 259);  // the table's top and front, in the chair's box
  }
};

TEST(SimSegmenter, LeaksStayAlongTheBoundaryWithTheTouchingObject) {
  const ChairOverTable scene;
  SegmenterParams p;
  p.boundary_sd_px = 0, p.boundary_sd_fraction = 0, p.thin_miss_probability = 0;
  p.leak_probability = 1.0, p.leak_max_px = 6;
  Rng rng(5);
  bool leaked_deep = false;
  for (int n = 0; n < 50; ++n) {
    const auto inside = decode(Segmenter(p).segment(scene.frame, scene.chair, rng), 80, 160);
    int deepest = -1;
    for (int r = 0; r < 160; ++r)
      for (int c = 0; c < 80; ++c) {
        const bool chair_pixel = r < 100;
        if (chair_pixel) {
          ASSERT_TRUE(inside[static_cast<size_t>(r) * 80 + c]) << "a chair pixel left out";
        }
        if (!chair_pixel && inside[static_cast<size_t>(r) * 80 + c]) deepest = std::max(deepest, r - 99);
      }
    ASSERT_GE(deepest, 1) << "a leak always reaches the first table row";
    ASSERT_LE(deepest, 6) << "a leak goes no deeper than leak_max_px";
    leaked_deep = leaked_deep || deepest == 6;
  }
  EXPECT_TRUE(leaked_deep);
  p.leak_probability = 0;
  const auto clean = decode(Segmenter(p).segment(scene.frame, scene.chair, rng), 80, 160);
  for (int r = 100; r < 160; ++r) ASSERT_FALSE(clean[static_cast<size_t>(r) * 80]) << "a table pixel without a leak";
}

TEST(SimSegmenter, ThinPartsAreMissedAtTheConfiguredRate) {
  Frame f = blank_frame();
  paint(f, 0, 300, 100, 359, 159);  // a seat ...
  paint(f, 0, 300, 160, 302, 239);  // ... on a 3 px leg
  const SimDetection d = detection_of(0, 300, 100, 359, 239);
  SegmenterParams p;
  p.boundary_sd_px = 0, p.boundary_sd_fraction = 0, p.leak_probability = 0, p.thin_part_px = 5;
  Rng rng(9);
  auto leg_pixels = [&](const SegmenterParams& params) {
    const auto inside = decode(Segmenter(params).segment(f, d, rng), 60, 140);
    int n = 0;
    for (int r = 60; r < 140; ++r) n += inside[static_cast<size_t>(r) * 60];
    return n;
  };
  p.thin_miss_probability = 1.0;
  EXPECT_EQ(leg_pixels(p), 0);
  p.thin_miss_probability = 0.0;
  EXPECT_EQ(leg_pixels(p), 80);
  p.thin_miss_probability = 0.5;
  int missed = 0;
  constexpr int kDraws = 2000;
  for (int i = 0; i < kDraws; ++i) missed += leg_pixels(p) == 0;
  EXPECT_NEAR(missed / double(kDraws), 0.5, 3 * std::sqrt(0.25 / kDraws));
}

TEST(SimSegmenter, AFalsePositiveMaskFollowsWhatMostOfItsBoxShows) {
  ChairOverTable scene;
  SimDetection fp = detection_of(-1, 290, 190, 399, 259);  // mostly table
  EXPECT_EQ(mask_target(scene.frame, fp), 1);
  fp.stair = 2;
  EXPECT_EQ(mask_target(scene.frame, fp), kPixelStairs - 2) << "a stairs detection follows its ramp";
}

TEST(SimSegmenter, MasksReplayFromTheSeed) {
  const ChairOverTable scene;
  const Segmenter segmenter(shipped());
  Rng a(77), b(77);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(segmenter.segment(scene.frame, scene.chair, a), segmenter.segment(scene.frame, scene.chair, b));
}

TEST(SimSegmenter, EncodingStartsOutsideAndCoversTheBox) {
  EXPECT_EQ(encode_mask_runs({1, 1, 0, 0, 1, 0}, 3, 2), (std::vector<uint32_t>{0, 2, 2, 1, 1}));
  EXPECT_EQ(encode_mask_runs({0, 0, 0, 0}, 2, 2), (std::vector<uint32_t>{4}));
}

TEST(SimSegmenter, EveryPublishedDetectionCarriesAValidMask) {
  ChairOverTable scene;
  building::Building building;
  building.objects.push_back({1, "chair", 0, 2.0, 2.0, 2.5, 2.5, 0.0, 0.8});
  building.objects.push_back({2, "table", 0, 1.5, 1.5, 2.0, 2.6, 0.0, 0.45});
  scene.frame.depth_m.assign(640 * 480, 2.0f);
  PerceptionParams params = load_perception_params(fsnav::Config::load(std::string(FSNAV_SOURCE_DIR) + "/config/perception.yaml"));
  params.detector.miss_base = 0, params.detector.miss_per_metre = 0, params.detector.miss_per_halving = 0;
  const Perception perception(params);
  Rng rng(3), mask_rng(4);
  const auto visible = visible_instances(scene.frame);
  std::vector<SimDetection> detections = perception.detect(visible, building, scene.frame, "chair", rng);
  ASSERT_FALSE(detections.empty());
  const Segmenter segmenter(params.segmenter);
  for (const SimDetection& d : detections) {
    const auto runs = segmenter.segment(scene.frame, d, mask_rng);
    ASSERT_FALSE(runs.empty());
    decode(runs, d.x1 - d.x0 + 1, d.y1 - d.y0 + 1);
  }
}

TEST(SimSegmenter, ConfigIsValidated) {
  auto text = fsnav::read_file(std::string(FSNAV_SOURCE_DIR) + "/config/perception.yaml");
  ASSERT_TRUE(text);
  const std::string yaml(text->begin(), text->end());
  const std::string key = "leak_probability: 0.2";
  const std::string bad = std::string(yaml).replace(yaml.find(key), key.size(), "leak_probability: 1.5");
  try {
    load_perception_params(fsnav::Config::parse(bad, "perception.yaml"));
    FAIL() << "expected a refusal";
  } catch (const fsnav::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("segmenter.leak_probability"), std::string::npos) << e.what();
  }
  const std::string missing = std::string(yaml).erase(yaml.find("segmenter:"), 1);
  EXPECT_THROW(load_perception_params(fsnav::Config::parse(missing, "perception.yaml")), fsnav::ConfigError);
}

}  // namespace
