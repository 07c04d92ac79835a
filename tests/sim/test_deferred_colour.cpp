// A frame rendered with its colour deferred (ColourPass::Deferred, the sim's images on request)
// has the depths, instances and seen cells of a full render, and Renderer::colour() then gives
// the very bytes of ColourPass::Now: over sampled starts turned and tilted, cluttered views and
// both ends of every stair of a generated two-floor building. Colouring anything but the
// renderer's latest deferred frame is refused with the reason, and the frame is left as it was.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fsnav/sim_bridge/episode_sampler.hpp"
#include "fsnav/sim_bridge/generator.hpp"
#include "fsnav/sim_bridge/perception.hpp"
#include "fsnav/sim_bridge/renderer.hpp"
#include "fsnav/sim_bridge/running_episode.hpp"

namespace fsnav::sim_bridge {
namespace {

building::Building two_floor_building() {
  return generate_building({.name = "deferred", .seed = 31, .floors = 2, .width_m = 14, .depth_m = 10, .clutter_per_room_max = 4});
}

std::vector<AgentState> poses(const building::Building& b) {
  std::vector<AgentState> out;
  for (const auto& e : sample_episodes(b, {"chair", "bed", "sofa", "toilet"}, 6, 3))
    for (double turn : {0.0, 1.4, 3.0})
      for (double tilt : {0.0, -0.52, 0.35}) {
        AgentState a;
        a.floor = e.floor, a.x = e.start_x, a.y = e.start_y, a.yaw = e.start_yaw + turn, a.tilt = tilt;
        out.push_back(a);
      }
  for (const building::Stair& s : b.stairs) {
    const double dx = (s.top_x - s.bottom_x) / s.length(), dy = (s.top_y - s.bottom_y) / s.length();
    AgentState foot;
    foot.floor = s.lower_floor, foot.x = s.bottom_x - 0.6 * dx, foot.y = s.bottom_y - 0.6 * dy, foot.yaw = std::atan2(dy, dx);
    AgentState head;
    head.floor = s.upper_floor, head.x = s.top_x + 0.6 * dx, head.y = s.top_y + 0.6 * dy, head.yaw = foot.yaw + M_PI;
    out.push_back(foot);
    out.push_back(head);
  }
  return out;
}

void expect_same_geometry(const Frame& deferred, const Frame& now, size_t pose) {
  EXPECT_EQ(deferred.depth_mm, now.depth_mm) << "pose " << pose;
  EXPECT_EQ(deferred.depth_m, now.depth_m) << "pose " << pose;
  EXPECT_EQ(deferred.instance, now.instance) << "pose " << pose;
  ASSERT_EQ(deferred.seen_cells.size(), now.seen_cells.size()) << "pose " << pose;
  for (size_t i = 0; i < now.seen_cells.size(); ++i)
    EXPECT_TRUE(deferred.seen_cells[i].row == now.seen_cells[i].row && deferred.seen_cells[i].col == now.seen_cells[i].col);
}

TEST(DeferredColour, GivesTheBytesOfAFullRenderAtEveryPose) {
  const building::Building b = two_floor_building();
  ASSERT_FALSE(b.stairs.empty());
  for (const auto& [width, height] : {std::pair{640, 480}, std::pair{320, 240}}) {
    CameraParams camera;
    camera.width = width, camera.height = height;
    const Renderer full(b, camera), deferring(b, camera);
    Frame now, deferred;  // reused across poses, as the sim reuses its frame
    const std::vector<AgentState> all = poses(b);
    for (size_t p = 0; p < all.size(); ++p) {
      full.render(all[p], now);
      EXPECT_FALSE(now.colour_pending());
      deferring.render(all[p], deferred, ColourPass::Deferred);
      ASSERT_TRUE(deferred.colour_pending());
      expect_same_geometry(deferred, now, p);
      if (p % 2 == 1) continue;  // every other frame's colour is never asked for, as in the sim
      ASSERT_EQ(deferring.colour(deferred), std::nullopt);
      EXPECT_FALSE(deferred.colour_pending());
      EXPECT_EQ(deferred.rgb.pixels, now.rgb.pixels) << width << "x" << height << " pose " << p;
      expect_same_geometry(deferred, now, p);
    }
  }
}

TEST(DeferredColour, OnlyTheRenderersLatestDeferredFrameIsColoured) {
  const building::Building b = two_floor_building();
  CameraParams camera;
  camera.width = 160, camera.height = 120;
  const Renderer renderer(b, camera), other(b, camera);
  const std::vector<AgentState> all = poses(b);
  Frame first, second, full;

  renderer.render(all[0], full);
  const auto not_pending = renderer.colour(full);
  ASSERT_TRUE(not_pending);
  EXPECT_NE(not_pending->find("not pending"), std::string::npos) << *not_pending;

  renderer.render(all[0], first, ColourPass::Deferred);
  const std::vector<uint8_t> before = first.rgb.pixels;
  renderer.render(all[1], second, ColourPass::Deferred);
  const auto stale = renderer.colour(first);
  ASSERT_TRUE(stale);
  EXPECT_NE(stale->find("another frame since"), std::string::npos) << *stale;
  EXPECT_TRUE(first.colour_pending()) << "a refused frame is left as it was";
  EXPECT_EQ(first.rgb.pixels, before);

  const auto foreign = other.colour(second);
  ASSERT_TRUE(foreign);
  EXPECT_NE(foreign->find("another renderer"), std::string::npos) << *foreign;

  EXPECT_EQ(renderer.colour(second), std::nullopt);
  renderer.render(all[1], full);
  EXPECT_EQ(second.rgb.pixels, full.rgb.pixels);
  const auto twice = renderer.colour(second);
  ASSERT_TRUE(twice) << "coloured once: no longer pending";
}

// The episode's step image: observe(Deferred) and step_rgb() give the step's image of
// observe(Now), and the same perception (it reads no colour).
TEST(DeferredColour, AnEpisodesStepImageIsShadedWhenAskedFor) {
  const building::Building b = two_floor_building();
  CameraParams camera;
  camera.width = 320, camera.height = 240;
  const Renderer renderer(b, camera);
  const Perception perception{PerceptionParams{}};
  const auto e = sample_episodes(b, {"chair", "bed", "sofa"}, 1, 7).front();
  const EpisodeSetup setup{e.episode_id, e.goal_category, e.floor, e.start_x, e.start_y, e.start_yaw, 20, 5};
  auto now = Episode::start(b, renderer, perception, setup);
  auto deferred = Episode::start(b, renderer, perception, setup);
  ASSERT_TRUE(now && deferred);
  for (const Action action : {Action::TurnLeft, Action::MoveForward, Action::LookDown, Action::MoveForward}) {
    const StepView& a = (*now)->observe(ColourPass::Now);
    const std::vector<uint8_t> expected = a.frame.rgb.pixels;
    const size_t detections = a.perception.detections.size();
    const StepView& d = (*deferred)->observe(ColourPass::Deferred);
    EXPECT_EQ(d.perception.detections.size(), detections);
    const auto rgb = (*deferred)->step_rgb();
    ASSERT_TRUE(rgb) << rgb.error();
    EXPECT_EQ((*rgb)->pixels, expected);
    (*now)->apply(action);
    (*deferred)->apply(action);
  }
  (*deferred)->observe(ColourPass::Deferred);
  (*now)->observe(ColourPass::Now);  // the shared renderer has drawn another frame since
  const auto refused = (*deferred)->step_rgb();
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().find("another frame since"), std::string::npos) << refused.error();
}

}  // namespace
}  // namespace fsnav::sim_bridge
