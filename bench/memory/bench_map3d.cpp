// bench_map3d: the memory's 3-D map on a generated 2-floor building (16 m × 12 m, seed 7).
// Keyframes at seeded random navigable poses of both floors carry the simulator's depth
// rendered at 80×60 (what the base sends: its 640×480 camera at depth_stride 8). Prints, from
// one run: CPU per keyframe write into CoordinateMemory with depth (validation + OcTree
// ray-cast insertion) beside the same write without depth (the baseline, what a keyframe
// costs today), the insertion alone at 80×60 and at 160×120 (and 80×60 at 0.2 m voxels), castRay
// per occlusion check, and
// the map's size. With --bt <file> it writes the 80×60 map as .bt (OctoMap's tools read it).
//   bench_map3d [keyframes] [--bt file]   (default 300 keyframes)
#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "fsnav/voxel_map/voxel_map.hpp"
#include "memory/rendered_views.hpp"

namespace {

using namespace fsnav;

double cpu_us() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e6 + t.tv_nsec * 1e-3;
}

struct Stats {
  double median = 0, p99 = 0, mean = 0;
};

Stats stats(std::vector<double> us) {
  std::sort(us.begin(), us.end());
  double sum = 0;
  for (double u : us) sum += u;
  return Stats{us[us.size() / 2], us[std::min(us.size() - 1, us.size() * 99 / 100)], sum / us.size()};
}

void print(const char* what, const Stats& s) {
  std::printf("  %-46s median %9.1f us  p99 %9.1f us  mean %9.1f us\n", what, s.median, s.p99, s.mean);
}

using View = testing::RenderedView;
using testing::depth_view;
using testing::keyframe_of;
using testing::render_views;

// CPU per CoordinateMemory::add_keyframe, with or without depth.
Stats keyframe_writes(const std::vector<View>& views, bool with_depth) {
  memory_store::MemoryConfig config = memory_store::fixtures::small_config();
  config.keyframes.per_floor_capacity = static_cast<int>(views.size());
  memory_store::CoordinateMemory memory(config);
  std::vector<double> us;
  for (size_t i = 0; i < views.size(); ++i) {
    memory_store::KeyframeRecord k = keyframe_of(views[i], static_cast<memory_store::KeyframeId>(i + 1), with_depth);
    const double t0 = cpu_us();
    const auto rejected = memory.add_keyframe(std::move(k));
    us.push_back(cpu_us() - t0);
    if (rejected) std::fprintf(stderr, "bench_map3d: keyframe rejected: %s\n", rejected->detail.c_str());
  }
  return stats(us);
}

Stats insertions(voxel_map::VoxelMap& map, const std::vector<View>& views, int width, int height) {
  std::vector<double> us;
  for (const View& v : views) {
    const double t0 = cpu_us();
    map.insert(depth_view(v, width, height));
    us.push_back(cpu_us() - t0);
  }
  return stats(us);
}

// Occlusion checks as recall makes them: camera of a keyframe to a point 0.5-5 m away, 0.5 m up.
Stats ray_casts(const voxel_map::VoxelMap& map, const std::vector<View>& views, int* blocked) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> range(0.5, 5.0), bearing(-0.69, 0.69);
  std::vector<double> us;
  *blocked = 0;
  for (int i = 0; i < 20000; ++i) {
    const View& v = views[rng() % views.size()];
    const double r = range(rng), b = v.agent.yaw + bearing(rng);
    const voxel_map::Point3 from{v.agent.x, v.agent.y, v.agent.z + 0.88};
    const voxel_map::Point3 to{v.agent.x + r * std::cos(b), v.agent.y + r * std::sin(b), v.agent.z + 0.5};
    const double t0 = cpu_us();
    *blocked += map.line_of_sight(from, to, 0.3) ? 0 : 1;
    us.push_back(cpu_us() - t0);
  }
  return stats(us);
}

}  // namespace

int main(int argc, char** argv) {
  int count = 300;
  std::string bt_path;
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--bt") == 0 && i + 1 < argc) {
      bt_path = argv[++i];
    } else {
      count = std::max(1, std::atoi(argv[i]));
    }
  }
  sim_bridge::GeneratorParams params;
  params.name = "map3d";
  params.seed = 7;
  params.floors = 2;
  const building::Building b = sim_bridge::generate_building(params);
  const std::vector<View> small = render_views(b, 80, 60, count, 5);
  const std::vector<View> large = render_views(b, 160, 120, count, 5);  // the same poses, 4x the pixels

  std::printf("bench_map3d: %d keyframes on 2 floors of a 16 x 12 m building, OcTree at 0.1 m, 5 m rays\n", count);
  std::printf("CPU per keyframe write (CoordinateMemory::add_keyframe, thumbnail decode included):\n");
  print("without depth (baseline: today's keyframe)", keyframe_writes(small, false));
  print("with 80x60 depth (validation + insertion)", keyframe_writes(small, true));
  std::printf("CPU per OcTree insertion alone (insertPointCloud, discretized):\n");
  voxel_map::VoxelMap map(voxel_map::MapSettings{0.1, 5.0});
  print("80x60 (depth_stride 8)", insertions(map, small, 80, 60));
  voxel_map::VoxelMap map_large(voxel_map::MapSettings{0.1, 5.0});
  print("160x120 (depth_stride 4)", insertions(map_large, large, 160, 120));
  voxel_map::VoxelMap map_coarse(voxel_map::MapSettings{0.2, 5.0});
  print("80x60 at 0.2 m voxels", insertions(map_coarse, small, 80, 60));
  int blocked = 0;
  const Stats casts = ray_casts(map, small, &blocked);
  std::printf("CPU per occlusion check (castRay, 0.5-5 m, 20000 checks, %d blocked):\n", blocked);
  print("line_of_sight", casts);
  std::printf("map: %zu nodes, %.1f MiB, known volume floor 0 %.0f m3, floor 1 %.0f m3; %zu occupied voxels\n",
              map.node_count(), map.approximate_bytes() / 1048576.0, map.known_volume_m3(-0.5, 2.5),
              map.known_volume_m3(2.5, 5.5), map.occupied_voxels().size());
  if (!bt_path.empty()) {
    std::ofstream(bt_path, std::ios::binary) << map.to_bt();
    std::printf("wrote %s\n", bt_path.c_str());
  }
  return 0;
}
