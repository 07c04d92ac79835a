// The renderer's output, pinned: FNV-1a hashes of every frame (RGB, both depths, the instance
// image, the seen cells) over poses in a generated two-floor building: sampled starts, turned,
// tilted down and up, and at both ends of every stair. The hashes were taken from the simple
// per-pixel renderer (main 39e38ac) before the first pass was reworked for speed, so any
// change to what a pixel shows, however small, fails here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "fsnav/sim_bridge/episode_sampler.hpp"
#include "fsnav/sim_bridge/generator.hpp"
#include "fsnav/sim_bridge/renderer.hpp"

namespace fsnav::sim_bridge {
namespace {

struct Fnv {
  uint64_t h = 1469598103934665603ull;
  void add(const void* data, size_t n) {
    const auto* p = static_cast<const uint8_t*>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  }
  template <class T>
  void add(const std::vector<T>& v) {
    add(v.data(), v.size() * sizeof(T));
  }
};

uint64_t frame_hash(const Frame& f) {
  Fnv fnv;
  fnv.add(f.rgb.pixels);
  fnv.add(f.depth_mm);
  fnv.add(f.depth_m);
  fnv.add(f.instance);
  for (const Cell& c : f.seen_cells) fnv.add(&c, sizeof c);
  return fnv.h;
}

building::Building two_floor_building() {
  return generate_building({.name = "identity", .seed = 23, .floors = 2, .width_m = 14, .depth_m = 10});
}

// Sampled starts, each turned and tilted; then each stair seen from its foot and its head.
std::vector<AgentState> poses(const building::Building& b) {
  std::vector<AgentState> out;
  for (const auto& e : sample_episodes(b, {"chair", "bed", "sofa", "toilet"}, 6, 5))
    for (double turn : {0.0, 2.2})
      for (double tilt : {0.0, -0.52, 0.35}) {
        AgentState a;
        a.floor = e.floor, a.x = e.start_x, a.y = e.start_y, a.yaw = e.start_yaw + turn, a.tilt = tilt;
        out.push_back(a);
      }
  for (const building::Stair& s : b.stairs) {
    const double dx = (s.top_x - s.bottom_x) / s.length(), dy = (s.top_y - s.bottom_y) / s.length();
    const double up = std::atan2(dy, dx);
    for (double tilt : {0.0, -0.52}) {
      AgentState foot;
      foot.floor = s.lower_floor, foot.x = s.bottom_x - 0.6 * dx, foot.y = s.bottom_y - 0.6 * dy, foot.yaw = up, foot.tilt = tilt;
      AgentState head;
      head.floor = s.upper_floor, head.x = s.top_x + 0.6 * dx, head.y = s.top_y + 0.6 * dy, head.yaw = up + M_PI, head.tilt = tilt;
      out.push_back(foot);
      out.push_back(head);
    }
  }
  return out;
}

// One hash over all poses at one camera size (a frame is reused, as the sim does).
uint64_t render_all(const building::Building& b, int width, int height) {
  CameraParams camera;
  camera.width = width, camera.height = height;
  Renderer renderer(b, camera);
  Frame frame;
  Fnv all;
  for (const AgentState& a : poses(b)) {
    renderer.render(a, frame);
    const uint64_t h = frame_hash(frame);
    all.add(&h, sizeof h);
  }
  return all.h;
}

// The poses show every kind of pixel, stair treads included.
TEST(RendererIdentity, PosesShowEveryKindOfSurface) {
  const building::Building b = two_floor_building();
  ASSERT_FALSE(b.stairs.empty());
  Renderer renderer(b, CameraParams{});
  size_t stair = 0, object = 0, wall = 0, floor = 0, ceiling = 0;
  for (const AgentState& a : poses(b)) {
    const Frame f = renderer.render(a);
    for (int32_t what : f.instance) {
      stair += stair_at_pixel(what) >= 0, object += what >= 0, wall += what == kPixelWall;
      floor += what == kPixelFloor, ceiling += what == kPixelCeiling;
    }
  }
  std::printf("stair %zu object %zu wall %zu floor %zu ceiling %zu\n", stair, object, wall, floor, ceiling);
  EXPECT_GT(stair, 10000u);
  EXPECT_GT(object, 10000u);
  EXPECT_GT(wall, 10000u);
  EXPECT_GT(floor, 10000u);
  EXPECT_GT(ceiling, 10000u);
}

// A cluttered building seen level (as the stack's camera always is) and tilted, each start
// turned towards the nearest objects: the box faces, tops and edges that the column
// segments resolve (column_segments.hpp), with walls behind them. Its hash is from the
// per-pixel first pass of main c089869.
building::Building cluttered_building() {
  return generate_building({.name = "identity-clutter", .seed = 41, .width_m = 16, .depth_m = 12, .clutter_per_room_max = 6});
}

std::vector<AgentState> object_poses(const building::Building& b) {
  std::vector<AgentState> out;
  for (const auto& e : sample_episodes(b, {"chair", "bed", "sofa", "toilet"}, 8, 9)) {
    std::vector<const building::ObjectBox*> near;
    for (const building::ObjectBox& o : b.objects)
      if (o.floor == e.floor) near.push_back(&o);
    const auto distance = [&](const building::ObjectBox* o) { return std::hypot(o->centre_x() - e.start_x, o->centre_y() - e.start_y); };
    std::sort(near.begin(), near.end(), [&](auto* p, auto* q) { return distance(p) < distance(q); });
    for (size_t k = 0; k < std::min<size_t>(3, near.size()); ++k)
      for (double tilt : {0.0, -0.52}) {
        AgentState a;
        a.floor = e.floor, a.x = e.start_x, a.y = e.start_y, a.tilt = tilt;
        a.yaw = std::atan2(near[k]->centre_y() - e.start_y, near[k]->centre_x() - e.start_x);
        out.push_back(a);
      }
  }
  return out;
}

TEST(RendererIdentity, FramesMatchThePerPixelRendererAmongObjects) {
  const building::Building b = cluttered_building();
  CameraParams camera;
  Renderer renderer(b, camera);
  Frame frame;
  Fnv all;
  size_t object = 0;
  for (const AgentState& a : object_poses(b)) {
    renderer.render(a, frame);
    for (int32_t what : frame.instance) object += what >= 0;
    const uint64_t h = frame_hash(frame);
    all.add(&h, sizeof h);
  }
  std::printf("object pixels %zu hash %016llx\n", object, static_cast<unsigned long long>(all.h));
  EXPECT_GT(object, 500000u);
  EXPECT_EQ(all.h, 0x37891752021b48acull);  // main c089869, before the column segments
}

TEST(RendererIdentity, FramesMatchThePerPixelRenderer640x480) {
  const building::Building b = two_floor_building();
  const uint64_t h = render_all(b, 640, 480);
  std::printf("hash 640x480 %016llx\n", static_cast<unsigned long long>(h));
  EXPECT_EQ(h, 0x5934676c6c3292daull);
}

TEST(RendererIdentity, FramesMatchThePerPixelRenderer320x240) {
  const building::Building b = two_floor_building();
  const uint64_t h = render_all(b, 320, 240);
  std::printf("hash 320x240 %016llx\n", static_cast<unsigned long long>(h));
  EXPECT_EQ(h, 0x33c0dd0699d052d6ull);
}

}  // namespace
}  // namespace fsnav::sim_bridge
