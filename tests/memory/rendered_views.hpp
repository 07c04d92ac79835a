#pragma once
// Keyframes of a generated building with the simulator's own depth (what the base sends: its
// 640×480 camera at depth_stride 8 gives 80×60): seeded random navigable poses on every floor,
// and views looking over a stair's opening from its upper floor. Shared by bench_map3d, the
// memory's floor tests and the bt2vrml test of fsnav-map --3d.
#include <cmath>
#include <random>
#include <vector>

#include "fsnav/sim_bridge/generator.hpp"
#include "fsnav/sim_bridge/renderer.hpp"
#include "fsnav/voxel_map/voxel_map.hpp"
#include "memory/memory_fixtures.hpp"

namespace fsnav::testing {

struct RenderedView {
  sim_bridge::AgentState agent;
  std::vector<uint16_t> depth_mm;
};

inline sim_bridge::CameraParams camera_of(int width, int height) {
  sim_bridge::CameraParams camera;
  camera.width = width;
  camera.height = height;
  return camera;
}

inline RenderedView rendered(const sim_bridge::Renderer& renderer, const building::Floor& floor, double x, double y,
                             double yaw) {
  sim_bridge::AgentState agent;
  agent.floor = floor.index;
  agent.x = x;
  agent.y = y;
  agent.z = floor.elevation_m;
  agent.yaw = yaw;
  return RenderedView{agent, renderer.render(agent).depth_mm};
}

// `count` views at seeded random navigable poses of random floors.
inline std::vector<RenderedView> render_views(const building::Building& b, int width, int height, int count,
                                              uint64_t seed) {
  const sim_bridge::Renderer renderer(b, camera_of(width, height));
  std::mt19937_64 rng(seed);
  std::vector<RenderedView> views;
  while (static_cast<int>(views.size()) < count) {
    const building::Floor& floor = b.floors[rng() % b.floors.size()];
    std::uniform_real_distribution<double> x(floor.grid.origin_x, floor.grid.origin_x + floor.cols() * floor.grid.resolution);
    std::uniform_real_distribution<double> y(floor.grid.origin_y, floor.grid.origin_y + floor.rows() * floor.grid.resolution);
    std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
    const double px = x(rng), py = y(rng), pyaw = yaw(rng);
    if (floor.navigable_at(px, py)) views.push_back(rendered(renderer, floor, px, py, pyaw));
  }
  return views;
}

// Views from the upper floor of `stair`, on its axis 0.5 to 3 m beyond the top, looking back
// over the opening the stair leaves in that floor (navigable poses only).
inline std::vector<RenderedView> views_over_stair(const building::Building& b, const building::Stair& stair, int width,
                                                  int height) {
  const sim_bridge::Renderer renderer(b, camera_of(width, height));
  const building::Floor& upper = b.floors[static_cast<size_t>(stair.upper_floor)];
  const double ux = (stair.top_x - stair.bottom_x) / stair.length(), uy = (stair.top_y - stair.bottom_y) / stair.length();
  std::vector<RenderedView> views;
  for (double beyond = 0.5; beyond <= 3.0; beyond += 0.25) {
    const double x = stair.top_x + beyond * ux, y = stair.top_y + beyond * uy;
    if (upper.navigable_at(x, y)) views.push_back(rendered(renderer, upper, x, y, std::atan2(-uy, -ux)));
  }
  return views;
}

inline voxel_map::DepthView depth_view(const RenderedView& v, int width, int height) {
  const sim_bridge::CameraParams camera = camera_of(width, height);
  voxel_map::DepthView d;
  d.camera = voxel_map::Point3{v.agent.x, v.agent.y, v.agent.z + camera.height_m};
  d.yaw = v.agent.yaw;
  d.width = width;
  d.height = height;
  d.fx = d.fy = camera.fx();
  d.cx = camera.cx();
  d.cy = camera.cy();
  d.depth_mm = v.depth_mm;
  return d;
}

// The keyframe write of an 80×60 view, with or without its depth.
inline memory_store::KeyframeRecord keyframe_of(const RenderedView& v, memory_store::KeyframeId id, bool with_depth) {
  memory_store::KeyframeRecord k = memory_store::fixtures::keyframe(id, v.agent.floor, v.agent.x, v.agent.y, v.agent.yaw);
  k.z = v.agent.z;
  if (with_depth) {
    const sim_bridge::CameraParams camera = camera_of(80, 60);
    k.depth = memory_store::KeyframeDepth{80, 60, camera.fx(), camera.fx(), camera.cx(), camera.cy(), camera.height_m,
                                          0.0, v.depth_mm};
  }
  return k;
}

}  // namespace fsnav::testing
