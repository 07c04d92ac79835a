// Per-step time of the reactive base at 640×480 (mapping + frontiers + planning + decision)
// over a closed-loop run in a synthetic multi-room world. Prints median, p99 and max.
//   bench_reactive [--config FILE] [--steps N]
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/reactive_base.hpp"
#include "reactive/synthetic_world.hpp"

using namespace fsnav::reactive_base;

namespace {
// CPU time of this thread: on a shared 2-core machine wall time mostly measures the neighbours.
double thread_cpu_ms() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

// FNV-1a over bytes: the run's actions and final maps in one line, so that two builds' runs can
// be compared (a speed change must leave them bit for bit the same).
struct Fnv1a {
  uint64_t h = 1469598103934665603ull;
  void add(const void* data, size_t n) {
    const auto* b = static_cast<const uint8_t*>(data);
    for (size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  }
};

void print_stats(const char* label, std::vector<double> ms) {
  std::sort(ms.begin(), ms.end());
  const auto pct = [&](double p) { return ms[std::min(ms.size() - 1, static_cast<size_t>(p * ms.size()))]; };
  std::printf("  %s ms: median %.2f  p99 %.2f  max %.2f\n", label, pct(0.5), pct(0.99), ms.back());
}
}  // namespace

int main(int argc, char** argv) {
  std::string config_path = std::string(FSNAV_SOURCE_DIR) + "/config/reactive_base.yaml";
  int steps = 300;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (!std::strcmp(argv[i], "--config")) config_path = argv[i + 1];
    if (!std::strcmp(argv[i], "--steps")) steps = std::stoi(argv[i + 1]);
  }
  const ReactiveConfig config = load_reactive_config(fsnav::Config::load(config_path));
  // 16 m × 12 m: four rooms off a corridor, the goal in the farthest one.
  testing::SyntheticWorld world(16.0);
  world.add_box(testing::Box{0, 5.0, 7.0, 5.1, 2.5});
  world.add_box(testing::Box{8.0, 5.0, 16.0, 5.1, 2.5});
  world.add_box(testing::Box{8.0, 0, 8.1, 4.0, 2.5});
  world.add_box(testing::Box{8.0, 6.0, 8.1, 16.0, 2.5});
  world.add_box(testing::Box{3.0, 8.0, 4.0, 9.0, 0.7});  // a table
  world.set_goal("chair", testing::Box{14.0, 14.0, 14.5, 14.5, 0.8});
  const CameraModel camera = testing::test_camera(640, 480);
  const std::vector<uint8_t> rgb = testing::grey_jpeg(640, 480);
  EpisodeContext context{"bench:0", "chair", FrontierChoice::Argmax, true, 500};
  ReactiveBase base(config, context);
  Pose3 pose{2.0, 2.0, 0, 0};
  uint64_t collisions = 0;
  std::vector<double> wall_ms, cpu_ms;
  std::vector<uint16_t> depth;
  int taken = 0;
  Fnv1a actions;
  for (int step = 0; step < steps; ++step) {
    const StepInput in = world.step_input(camera, pose, step, collisions, rgb, depth);
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_ms();
    const Decision d = base.step(in);
    cpu_ms.push_back(thread_cpu_ms() - c0);
    wall_ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    ++taken;
    actions.add(&d.action, sizeof d.action);
    if (d.action == ActionKind::Stop) break;
    world.apply(d.action, pose, collisions);
  }
  std::printf("bench_reactive: %d steps at %dx%d, depth stride %d, explored %.1f m^2\n", taken, camera.width,
              camera.height, config.map.depth_stride, base.current_floor().occupancy.explored_m2());
  const FloorState& floor = base.current_floor();
  Fnv1a maps;
  const auto& states = floor.occupancy.states();
  maps.add(states.data(), static_cast<size_t>(states.rows()) * states.cols() * sizeof(*states.data()));
  const auto& values = floor.values.cells();
  maps.add(values.data(), static_cast<size_t>(values.rows()) * values.cols() * sizeof(*values.data()));
  for (const Frontier& f : floor.frontiers) {
    maps.add(&f.id, sizeof f.id);
    maps.add(&f.waypoint_cell, sizeof f.waypoint_cell);
    maps.add(&f.size_cells, sizeof f.size_cells);
    maps.add(&f.value, sizeof f.value);
  }
  std::printf("  actions %016llx  maps %016llx\n", static_cast<unsigned long long>(actions.h),
              static_cast<unsigned long long>(maps.h));
  print_stats("per-step cpu ", cpu_ms);
  print_stats("per-step wall", wall_ms);
  std::vector<size_t> order(cpu_ms.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return cpu_ms[a] > cpu_ms[b]; });
  std::printf("  slowest steps (cpu ms):");
  for (size_t i = 0; i < std::min<size_t>(5, order.size()); ++i) std::printf(" %zu:%.1f", order[i], cpu_ms[order[i]]);
  std::printf("\n");
  return 0;
}
