// bench_memory: retrieval latency (median, p99) and memory use of the coordinate-anchored
// memory with 1 000 and 10 000 keyframes on one 100 m × 100 m floor. Every keyframe comes
// with its observation: a 79°, 5 m view wedge of occupancy cells, room votes, and the
// sightings of the objects inside the wedge. Seeded: the same figures on every run.
//   bench_memory [queries] [keyframes...]   (default: 2000 queries, 1000 and 10000 keyframes)
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>

#include "memory/memory_fixtures.hpp"

namespace {

using namespace fsnav;
using namespace fsnav::memory_store;
using Clock = std::chrono::steady_clock;

constexpr double kSide = 100.0;
constexpr double kRange = 5.0;
constexpr int kObjects = 3000;

struct Percentiles {
  double median_us = 0;
  double p99_us = 0;
};

Percentiles percentiles(std::vector<double> us) {
  std::sort(us.begin(), us.end());
  return Percentiles{us[us.size() / 2], us[std::min(us.size() - 1, us.size() * 99 / 100)]};
}

// Resident set size from /proc (the bench's own process).
double rss_mib() {
  std::ifstream statm("/proc/self/statm");
  long pages_total = 0, pages_resident = 0;
  statm >> pages_total >> pages_resident;
  return static_cast<double>(pages_resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1048576.0;
}

struct World {
  std::vector<Sighting> objects;
  // Room type of a 10 m block: a checkerboard of the configured rooms.
  std::string room_at(const MemoryConfig& c, double x, double y) const {
    const size_t block = static_cast<size_t>(x / 10.0) * 7 + static_cast<size_t>(y / 10.0);
    return c.room_types[block % c.room_types.size()];
  }
};

World make_world(const MemoryConfig& config, std::mt19937& rng) {
  std::uniform_real_distribution<double> coord(0.0, kSide);
  std::uniform_int_distribution<size_t> category(0, config.object_categories.size() - 1);
  World world;
  for (int i = 0; i < kObjects; ++i) {
    world.objects.push_back(Sighting{config.object_categories[category(rng)], coord(rng), coord(rng), 0.5, 0.9f});
  }
  return world;
}

// A 160×120 thumbnail with a gradient and noise: about the size of a rendered view's JPEG.
std::vector<uint8_t> textured_thumbnail(std::mt19937& rng) {
  std::uniform_int_distribution<int> noise(0, 40);
  Image image = make_image(160, 120, 3);
  for (int r = 0; r < image.height; ++r) {
    for (int c = 0; c < image.width; ++c) {
      for (int ch = 0; ch < 3; ++ch) image.at(r, c)[ch] = static_cast<uint8_t>(r + c / 2 + ch * 30 + noise(rng));
    }
  }
  return encode_jpeg(image, 80);
}

std::vector<Sighting> seen_from(const World& world, const Pose2& pose, double hfov) {
  std::vector<Sighting> seen;
  for (const auto& o : world.objects) {
    const double d = distance(o.x, o.y, pose.x, pose.y);
    if (d > kRange || d < 0.5) continue;
    if (std::abs(wrap_angle(std::atan2(o.y - pose.y, o.x - pose.x) - pose.yaw)) <= hfov / 2) seen.push_back(o);
  }
  return seen;
}

void run(size_t keyframe_count, size_t query_count) {
  MemoryConfig config = fixtures::small_config();
  config.keyframes.per_floor_capacity = static_cast<int>(keyframe_count);
  std::mt19937 rng(20240611u + static_cast<unsigned>(keyframe_count));
  const World world = make_world(config, rng);
  std::uniform_real_distribution<double> coord(0.0, kSide), yaw(-M_PI, M_PI);

  const std::vector<uint8_t> jpeg = textured_thumbnail(rng);
  const double rss_before = rss_mib();
  CoordinateMemory memory(config);
  size_t footprint_cells = 0;
  double ingest_s = 0;
  for (KeyframeId id = 1; id <= keyframe_count; ++id) {
    const Pose2 pose{coord(rng), coord(rng), yaw(rng)};
    KeyframeRecord k = fixtures::keyframe(id, 0, pose.x, pose.y, pose.yaw, static_cast<int>(id));
    k.jpeg = jpeg;
    ObservationRecord o = fixtures::observation(0, id, fixtures::view_wedge(fixtures::test_grid(), pose, k.hfov_rad, kRange),
                                                {{world.room_at(config, pose.x, pose.y), 0.8f}},
                                                seen_from(world, pose, k.hfov_rad));
    o.pose = pose;
    footprint_cells += o.footprint.size();
    const auto start = Clock::now();
    if (memory.add_keyframe(std::move(k)) || memory.add_observation(o)) {
      std::fprintf(stderr, "bench write rejected\n");
      return;
    }
    ingest_s += std::chrono::duration<double>(Clock::now() - start).count();
  }

  std::vector<double> retrieve_us, summary_us;
  size_t answered = 0;
  for (size_t i = 0; i < query_count; ++i) {
    const RetrievalQuery q{0, coord(rng), coord(rng), kNoKeyframe, 4};
    const auto start = Clock::now();
    const Retrieval r = memory.retrieve(q);
    retrieve_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
    if (!r.keyframes.empty()) ++answered;
  }
  for (int i = 0; i < 20; ++i) {
    const auto start = Clock::now();
    const FloorSummaries s = memory.floor_summaries(0);
    summary_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  }
  std::vector<double> montage_us;
  for (int i = 0; i < 20; ++i) {
    const auto start = Clock::now();
    const Montage m = memory.montage(0, 8);
    montage_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - start).count());
  }
  const Percentiles r = percentiles(retrieve_us), s = percentiles(summary_us), m = percentiles(montage_us);
  std::printf("%6zu keyframes: retrieve median %.1f us, p99 %.1f us (%zu queries, %.0f%% with a view) | "
              "floor summary median %.0f us | montage(8) median %.0f us\n",
              keyframe_count, r.median_us, r.p99_us, query_count, 100.0 * answered / query_count, s.median_us,
              m.median_us);
  std::printf("%6s            memory %.1f MiB counted (%zu cells, %zu B thumbnails), RSS +%.1f MiB | "
              "write (keyframe + observation) %.2f ms mean, %.0f footprint cells per view\n",
              "", memory.approximate_bytes() / 1048576.0, memory.grid().cell_count(), jpeg.size(),
              rss_mib() - rss_before, 1e3 * ingest_s / keyframe_count,
              static_cast<double>(footprint_cells) / keyframe_count);
}

}  // namespace

int main(int argc, char** argv) {
  // bench_memory [queries] [keyframes...]: run one size per process for a clean RSS figure.
  const size_t queries = argc > 1 ? std::stoul(argv[1]) : 2000;
  std::vector<size_t> sizes;
  for (int i = 2; i < argc; ++i) sizes.push_back(std::stoul(argv[i]));
  if (sizes.empty()) sizes = {1000, 10000};
  for (size_t n : sizes) run(n, queries);
  return 0;
}
