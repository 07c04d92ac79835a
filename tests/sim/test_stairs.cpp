// Stair ramps as the camera and the detector see them, against hand-computed cases on the
// two-floor fixture (ramp from (1, 1) at z 0 up to (4, 1) at z 3: 45°, 1 m wide).
#include <gtest/gtest.h>

#include <cmath>

#include "fsnav/sim_bridge/perception.hpp"
#include "fsnav/sim_bridge/renderer.hpp"
#include "sim_fixtures.hpp"

using namespace fsnav::sim_bridge;
namespace building = fsnav::building;
using namespace fsnav::sim_bridge::testing;

namespace {

const int32_t kRamp = kPixelStairs - 0;

CameraParams small_camera() {
  CameraParams camera;
  camera.width = 320, camera.height = 240;
  return camera;
}

size_t centre_column(const CameraParams& c, int row) { return static_cast<size_t>(row) * c.width + c.width / 2; }

// Height above the rendered floor of a centre-column pixel at planar depth d (tilt 0).
double height_of(const CameraParams& c, double eye, int row, double depth) {
  return eye - (row + 0.5 - c.cy()) / c.fx() * depth;
}

PerceptionParams shipped() {
  return load_perception_params(fsnav::Config::load(std::string(FSNAV_SOURCE_DIR) + "/config/perception.yaml"));
}

TEST(SimStairs, RampRisesOutOfItsLowerFloor) {
  const building::Building b = two_floors();
  const CameraParams camera = small_camera();
  Renderer renderer(b, camera);
  AgentState agent;
  agent.x = 0.3, agent.y = 1.0;  // 0.7 m before the ramp's bottom, facing up it
  const Frame frame = renderer.render(agent);
  // The centre ray (horizontal, z 0.88) meets the 45° surface where x − 1 = 0.88.
  const size_t centre = centre_column(camera, camera.height / 2);
  EXPECT_EQ(frame.instance[centre], kRamp);
  EXPECT_NEAR(frame.depth_m[centre], 0.7 + 0.88, 0.01);
  // Up the centre column the ramp's points rise, from the floor to well above 0.2 m.
  double last = -1, highest = -1;
  int ramp_pixels = 0;
  for (int row = camera.height - 1; row >= 0; --row) {
    const size_t k = centre_column(camera, row);
    if (frame.instance[k] != kRamp) continue;
    const double z = height_of(camera, camera.height_m, row, frame.depth_m[k]);
    EXPECT_NEAR(z, frame.depth_m[k] - 0.7, 0.02) << "row " << row;  // on the surface z = x − 1
    EXPECT_GT(z, last - 1e-3) << "row " << row;
    last = z, highest = std::max(highest, z), ++ramp_pixels;
  }
  EXPECT_GT(ramp_pixels, 50);
  EXPECT_GT(highest, 2.0);
  EXPECT_EQ(stair_at_pixel(kRamp), 0);
  EXPECT_EQ(stair_at_pixel(kPixelFloor), -1);
  EXPECT_EQ(stair_at_pixel(0), -1);
}

TEST(SimStairs, RampDescendsThroughAnOpeningOfItsUpperFloor) {
  const building::Building b = two_floors();
  const CameraParams camera = small_camera();
  Renderer renderer(b, camera);
  AgentState agent;
  // On floor 1, 0.3 m beyond the ramp's top (x = 4), facing down it, looking 30° down.
  agent.floor = 1, agent.z = 3.0, agent.x = 4.3, agent.y = 1.0, agent.yaw = M_PI;
  agent.tilt = -M_PI / 6;
  const Frame frame = renderer.render(agent);
  int on_surface = 0, on_far_edge = 0, floor_over_opening = 0;
  const double fx = camera.fx(), ct = std::cos(agent.tilt), st = std::sin(agent.tilt);
  for (int row = 0; row < camera.height; ++row) {
    const size_t k = centre_column(camera, row);
    if (frame.depth_m[k] <= 0) continue;
    // Tilted camera: the ray's rise and its horizontal run per unit of planar depth.
    const double v = (row + 0.5 - camera.cy()) / fx;
    const double z = camera.height_m + frame.depth_m[k] * (st - v * ct);
    const double x = agent.x - frame.depth_m[k] * (ct + v * st);
    if (frame.instance[k] == kRamp) {
      // Either the surface, 3 m below floor 1 at x = 1 (z = x − 4), or the opening's far
      // edge at x = 1 for rays too shallow to meet the 45° surface.
      const bool surface = std::abs(z - (x - 4.0)) < 0.03, edge = std::abs(x - 1.0) < 0.03 && z < 0 && z > -3;
      EXPECT_TRUE(surface || edge) << "row " << row << " x " << x << " z " << z;
      on_surface += surface, on_far_edge += edge;
    }
    if (frame.instance[k] == kPixelFloor && x > 1.0 && x < 4.0) ++floor_over_opening;
  }
  EXPECT_GT(on_surface, 10);
  EXPECT_GT(on_far_edge, 10);
  EXPECT_EQ(floor_over_opening, 0);
}

TEST(SimStairs, FromInsideTheOpeningTheRampAndItsEdgeAreSeen) {
  const building::Building b = two_floors();
  const CameraParams camera = small_camera();
  Renderer renderer(b, camera);
  AgentState agent;
  agent.floor = 1, agent.x = 2.8, agent.y = 1.0, agent.z = 1.8;  // 60 % up: the eye is 0.32 m below floor 1
  const size_t centre = centre_column(camera, camera.height / 2);
  // Facing up: the surface (z = x − 4 relative to floor 1) at x = 3.68.
  const Frame up = renderer.render(agent);
  EXPECT_EQ(up.instance[centre], kRamp);
  EXPECT_NEAR(up.depth_m[centre], 0.88, 0.01);
  // Facing down: the ray stays above the surface and meets the opening's edge at x = 1.
  agent.yaw = M_PI;
  const Frame down = renderer.render(agent);
  EXPECT_EQ(down.instance[centre], kRamp);
  EXPECT_NEAR(down.depth_m[centre], 1.8, 0.01);
  for (float d : down.depth_m) EXPECT_GE(d, 0.0f);
}

TEST(SimStairs, DetectorReportsStairsWithMedianDepthAtTheConfiguredMissRate) {
  const building::Building b = two_floors();
  const CameraParams camera = small_camera();
  Renderer renderer(b, camera);
  AgentState agent;
  agent.x = 0.3, agent.y = 1.0;
  const Frame frame = renderer.render(agent);
  const auto stairs = visible_stairs(frame);
  ASSERT_EQ(stairs.size(), 1u);
  EXPECT_TRUE(visible_instances(frame).empty());
  const VisibleInstance& v = stairs.front();
  EXPECT_EQ(v.object, 0);
  EXPECT_GT(v.median_depth_m, 1.0f);
  EXPECT_LT(v.median_depth_m, 3.0f);

  PerceptionParams params = shipped();
  params.detector.false_positives_per_frame = 0;
  Perception perception(params);
  const double expected = params.stairs.miss_probability(v.median_depth_m, v.pixels / double(camera.width * camera.height));
  constexpr int kDraws = 20000;
  Rng rng(21);
  int missed = 0;
  for (int i = 0; i < kDraws; ++i) {
    const auto detections = perception.detect({}, b, frame, "bed", rng, stairs);
    if (detections.empty()) {
      ++missed;
      continue;
    }
    ASSERT_EQ(detections.size(), 1u);
    const SimDetection& d = detections.front();
    ASSERT_EQ(d.category, "stairs");
    ASSERT_EQ(d.stair, 0);
    ASSERT_EQ(d.object, -1);
    ASSERT_EQ(d.median_depth_m, v.median_depth_m);
    ASSERT_EQ(d.x0, v.x0);
    ASSERT_EQ(d.y1, v.y1);
  }
  EXPECT_NEAR(missed / double(kDraws), expected, 3.0 * std::sqrt(expected * (1 - expected) / kDraws));
  // The full pipeline reports them too, and a view without stairs has none.
  bool reported = false;
  Rng mask_rng(8);
  for (int i = 0; i < 20 && !reported; ++i)
    for (const auto& d : perception.run(frame, b, agent, "bed", rng, mask_rng).detections) reported = reported || d.category == "stairs";
  EXPECT_TRUE(reported);
  agent.yaw = M_PI;
  EXPECT_TRUE(visible_stairs(renderer.render(agent)).empty());
}

TEST(SimStairs, StairsDetectorConfigIsValidated) {
  auto text = fsnav::read_file(std::string(FSNAV_SOURCE_DIR) + "/config/perception.yaml");
  ASSERT_TRUE(text);
  std::string yaml(text->begin(), text->end());
  const std::string bad = std::string(yaml).replace(yaml.find("min_pixels: 100"), 15, "min_pixels: 0");
  try {
    load_perception_params(fsnav::Config::parse(bad, "perception.yaml"));
    FAIL() << "expected a refusal";
  } catch (const fsnav::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("stairs_detector.min_pixels"), std::string::npos) << e.what();
  }
  const std::string missing = std::string(yaml).erase(yaml.find("stairs_detector:"), 1);
  EXPECT_THROW(load_perception_params(fsnav::Config::parse(missing, "perception.yaml")), fsnav::ConfigError);
}

}  // namespace
