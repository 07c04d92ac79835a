// Simulated perception: measured rates over many seeded frames match the configured ones
// (config/perception.yaml) within 3 standard errors (stated per test); the compute model
// refuses a stack that does not fit the card.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>

#include "fsnav/sim_bridge/perception.hpp"
#include "sim_fixtures.hpp"

using namespace fsnav::sim_bridge;
namespace building = fsnav::building;

namespace {

PerceptionParams shipped() {
  return load_perception_params(fsnav::Config::load(std::string(FSNAV_SOURCE_DIR) + "/config/perception.yaml"));
}

struct Scene {
  building::Building building;
  Frame frame;
};

Scene one_object(const std::string& category) {
  Scene s{fsnav::sim_bridge::testing::box_room(4.0, 4.0), {}};
  s.building.objects.push_back({1, category, 0, 2.0, 2.0, 2.5, 2.5, 0.0, 0.5});
  s.frame.rgb = fsnav::make_image(640, 480);
  s.frame.depth_m.assign(640 * 480, 2.0f);
  return s;
}

constexpr int kDraws = 20000;

double tolerance(double p) { return 3.0 * std::sqrt(p * (1 - p) / kDraws); }

// visible_in reads the instance image a run of equal ids at a time; compared here with a
// per-pixel count, box and median (sorted) on a frame of random blocks of objects and stairs.
TEST(SimPerception, VisibleInstancesMatchAPerPixelCount) {
  const int w = 64, h = 48;
  Frame frame;
  frame.rgb = fsnav::make_image(w, h);
  frame.instance.assign(static_cast<size_t>(w) * h, kPixelFloor);
  frame.depth_m.assign(frame.instance.size(), 0.0f);
  Rng rng(4);
  const int32_t ids[] = {0, 3, 7, kPixelStairs - 0, kPixelStairs - 2, kPixelWall};
  for (int block = 0; block < 40; ++block) {
    const int32_t id = ids[rng.below(std::size(ids))];
    const int x0 = static_cast<int>(rng.below(w)), y0 = static_cast<int>(rng.below(h));
    const int x1 = std::min(w - 1, x0 + static_cast<int>(rng.below(12))), y1 = std::min(h - 1, y0 + static_cast<int>(rng.below(9)));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) frame.instance[static_cast<size_t>(y) * w + x] = id;
  }
  for (float& d : frame.depth_m) d = static_cast<float>(rng.uniform(0.5, 6.0));
  const VisibleSet seen = visible_in(frame);
  auto check = [&](const std::vector<VisibleInstance>& found, auto index_of, int count) {
    size_t n = 0;
    for (int index = 0; index < count; ++index) {
      std::vector<float> depths;
      int x0 = w, y0 = h, x1 = -1, y1 = -1;
      for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
          if (index_of(frame.instance[static_cast<size_t>(y) * w + x]) == index) {
            depths.push_back(frame.depth_m[static_cast<size_t>(y) * w + x]);
            x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
          }
      if (depths.empty()) continue;
      ASSERT_LT(n, found.size());
      const VisibleInstance& v = found[n++];
      std::sort(depths.begin(), depths.end());
      EXPECT_EQ(v.object, index);
      EXPECT_EQ(v.pixels, static_cast<int>(depths.size())) << "instance " << index;
      EXPECT_EQ(v.x0, x0);
      EXPECT_EQ(v.y0, y0);
      EXPECT_EQ(v.x1, x1);
      EXPECT_EQ(v.y1, y1);
      EXPECT_EQ(v.median_depth_m, depths[depths.size() / 2]) << "instance " << index;
    }
    EXPECT_EQ(n, found.size());
  };
  check(seen.objects, [](int32_t id) { return id >= 0 ? id : -1; }, 8);
  check(seen.stairs, stair_at_pixel, 3);
  EXPECT_GE(seen.objects.size(), 2u);
  EXPECT_GE(seen.stairs.size(), 1u);
}

// Instances of up to a whole frame's pixels (visible_in's radix selection of the median, not
// only introselect's few values), depths with many repeats and with distinct values, and a
// depth of 0: the median is still the sorted middle value.
TEST(SimPerception, MediansOfLargeInstancesAreTheSortedMiddle) {
  const int w = 640, h = 480;
  Rng rng(9);
  for (int trial = 0; trial < 6; ++trial) {
    Frame frame;
    frame.rgb = fsnav::make_image(w, h);
    frame.instance.assign(static_cast<size_t>(w) * h, kPixelWall);
    frame.depth_m.assign(frame.instance.size(), 0.0f);
    for (int block = 0; block < 12; ++block) {
      const int32_t id = static_cast<int32_t>(rng.below(4));
      const int x0 = static_cast<int>(rng.below(w)), y0 = static_cast<int>(rng.below(h));
      const int x1 = std::min(w - 1, x0 + static_cast<int>(rng.below(400))), y1 = std::min(h - 1, y0 + static_cast<int>(rng.below(300)));
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) frame.instance[static_cast<size_t>(y) * w + x] = id;
    }
    for (float& d : frame.depth_m) {
      const double u = rng.uniform(0.0, 6.0);
      d = trial % 2 ? static_cast<float>(std::round(u * 20) / 20) : static_cast<float>(u);  // repeats, or distinct
      if (rng.below(50) == 0) d = 0.0f;
    }
    std::vector<std::vector<float>> depths(4);
    for (size_t k = 0; k < frame.instance.size(); ++k)
      if (frame.instance[k] >= 0) depths[static_cast<size_t>(frame.instance[k])].push_back(frame.depth_m[k]);
    size_t large = 0;
    for (const VisibleInstance& v : visible_in(frame).objects) {
      std::vector<float>& d = depths[static_cast<size_t>(v.object)];
      std::sort(d.begin(), d.end());
      large += d.size() >= 1000;
      EXPECT_EQ(v.median_depth_m, d[d.size() / 2]) << "trial " << trial << " instance " << v.object << " of " << d.size() << " pixels";
    }
    EXPECT_GE(large, 1u);
  }
}

TEST(SimPerception, MissRateFollowsDistanceAndArea) {
  PerceptionParams params = shipped();
  params.detector.false_positives_per_frame = 0;
  Perception perception(params);
  Scene s = one_object("chair");
  const double area = 0.005;  // a quarter of the reference area: two halvings
  const VisibleInstance v{0, static_cast<int>(area * 640 * 480), 100, 100, 140, 140, 3.0f};
  const double expected = perception.miss_probability(3.0, area);
  const auto& d = params.detector;
  EXPECT_NEAR(expected, d.miss_base + 2 * d.miss_per_metre + 2 * d.miss_per_halving, 1e-9);
  EXPECT_GT(perception.miss_probability(4.0, area), expected);
  EXPECT_LT(perception.miss_probability(3.0, 2 * area), expected);
  Rng rng(11);
  int missed = 0;
  for (int i = 0; i < kDraws; ++i) missed += perception.detect({v}, s.building, s.frame, "chair", rng).empty();
  EXPECT_NEAR(missed / double(kDraws), expected, tolerance(expected));
}

TEST(SimPerception, ConfusionPairsAreReportedAtTheConfiguredRate) {
  PerceptionParams params = shipped();
  params.detector.false_positives_per_frame = 0;
  Perception perception(params);
  Scene s = one_object("cushion");
  const VisibleInstance v{0, 40000, 100, 100, 300, 300, 1.0f};
  Rng rng(12);
  int detected = 0, as_pillow = 0;
  for (int i = 0; i < kDraws; ++i)
    for (const auto& det : perception.detect({v}, s.building, s.frame, "cushion", rng)) {
      ++detected;
      as_pillow += det.category == "pillow";
      EXPECT_EQ(det.object, 0);
    }
  const double p = params.detector.confusion_probability;
  EXPECT_NEAR(as_pillow / double(detected), p, 3.0 * std::sqrt(p * (1 - p) / detected));
}

TEST(SimPerception, FalsePositivesPerFrameAndTheirGoalShare) {
  PerceptionParams params = shipped();
  Perception perception(params);
  Scene s = one_object("chair");
  Rng rng(13);
  int total = 0, of_goal = 0;
  for (int i = 0; i < kDraws; ++i)
    for (const auto& det : perception.detect({}, s.building, s.frame, "toilet", rng)) {
      ++total;
      of_goal += det.category == "toilet";
      EXPECT_EQ(det.object, -1);
      EXPECT_LE(det.x1, 639);
      EXPECT_LE(det.y1, 479);
    }
  const double rate = params.detector.false_positives_per_frame;
  EXPECT_NEAR(total / double(kDraws), rate, 3.0 * std::sqrt(rate / kDraws));  // Poisson
  EXPECT_GT(of_goal, total * params.detector.false_positive_goal_share * 0.6);
}

TEST(SimPerception, RoomClassifierAccuracy) {
  Perception perception(shipped());
  Rng rng(14);
  int correct = 0;
  for (int i = 0; i < kDraws; ++i) {
    const auto rooms = perception.classify_room("kitchen", rng);
    ASSERT_FALSE(rooms.empty());
    double sum = 0;
    for (const auto& r : rooms) sum += r.second;
    ASSERT_NEAR(sum, 1.0, 1e-4);
    correct += rooms.front().first == "kitchen";
  }
  const double p = perception.params().rooms.accuracy;
  EXPECT_NEAR(correct / double(kDraws), p, tolerance(p));
  EXPECT_TRUE(perception.classify_room("none", rng).empty());
}

TEST(SimPerception, ImageTextScoreRisesWithGoalPixelsAndRoomAffinity) {
  PerceptionParams params = shipped();
  params.image_text.noise_sd = 0;
  Perception perception(params);
  Scene s = one_object("bed");
  Rng rng(15);
  const float empty = perception.image_text_score({}, s.building, s.frame, "hallway", "bed", rng);
  const float room = perception.image_text_score({}, s.building, s.frame, "bedroom", "bed", rng);
  const float goal = perception.image_text_score({{0, 20000, 0, 0, 100, 100, 2.0f}}, s.building, s.frame, "bedroom", "bed", rng);
  EXPECT_LT(empty, room);
  EXPECT_LT(room, goal);
}

TEST(SimPerception, StackThatDoesNotFitTheCardIsRefused) {
  const std::string yaml = R"(
detector: {miss_base: 0.1, miss_per_metre: 0.06, miss_per_halving: 0.08, reference_area_fraction: 0.02, miss_max: 0.95,
  min_pixels: 30, max_range_m: 5, true_score_mean: 0.7, true_score_sd: 0.1, false_positives_per_frame: 0.05,
  false_positive_goal_share: 0.3, false_score_mean: 0.45, false_score_sd: 0.1, confusion_probability: 0.1, confusion_pairs: []}
stairs_detector: {miss_base: 0.15, miss_per_metre: 0.05, miss_per_halving: 0.08, reference_area_fraction: 0.05,
  miss_max: 0.95, min_pixels: 100, max_range_m: 5, true_score_mean: 0.65, true_score_sd: 0.1}
image_text: {base: 0.1, goal_weight: 0.5, goal_saturation_fraction: 0.05, cooccurrence_weight: 0.2, room_weight: 0.1, noise_sd: 0.03}
room_classifier: {accuracy: 0.7, top_probability_min: 0.4, top_probability_max: 0.9}
compute:
  gpu: RTX 3090
  gpu_memory_gb: 24
  models:
    big_vlm: {role: image_text, latency_ms: 300, memory_gb: 20}
    detector: {role: detector, latency_ms: 100, memory_gb: 6}
)";
  try {
    load_perception_params(fsnav::Config::parse(yaml, "perception.yaml"));
    FAIL() << "expected a refusal";
  } catch (const fsnav::ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("need 26 GB but the RTX 3090 has 24 GB"), std::string::npos) << m;
    EXPECT_NE(m.find("big_vlm 20 GB"), std::string::npos) << m;
    EXPECT_NE(m.find("detector 6 GB"), std::string::npos) << m;
  }
}

TEST(SimPerception, BadConfusionPairIsRefused) {
  auto text = fsnav::read_file(std::string(FSNAV_SOURCE_DIR) + "/config/perception.yaml");
  ASSERT_TRUE(text);
  std::string yaml(text->begin(), text->end());
  yaml.replace(yaml.find("cushion/pillow"), 14, "cushion/unicorn");
  EXPECT_THROW(load_perception_params(fsnav::Config::parse(yaml, "perception.yaml")), fsnav::ConfigError);
}

}  // namespace
