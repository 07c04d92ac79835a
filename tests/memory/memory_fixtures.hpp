#pragma once
// Builders shared by the memory tests and bench_memory: a small configuration, thumbnails,
// keyframe/observation records and the occupancy cells a view wedge covers.
#include <cmath>
#include <vector>

#include "fsnav/common/image.hpp"
#include "fsnav/memory_store/coordinate_memory.hpp"
#include "voxel_map/wall_view.hpp"

namespace fsnav::memory_store::fixtures {

inline MemoryConfig small_config() {
  MemoryConfig c;
  c.object_categories = {"chair", "bed", "sink", "tv_monitor", "plant", "sofa"};
  c.room_types = {"bedroom", "kitchen", "bathroom", "living_room", "hallway"};
  return c;
}

// A flat-colour thumbnail; `shade` makes tiles tell apart.
inline std::vector<uint8_t> thumbnail(int width = 160, int height = 120, uint8_t shade = 128) {
  Image image = make_image(width, height, 3);
  for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = static_cast<uint8_t>(shade + (i % 3) * 20);
  return encode_jpeg(image, 80);
}

inline KeyframeRecord keyframe(KeyframeId id, int floor, double x, double y, double yaw, int step = 0) {
  static const std::vector<uint8_t> jpeg = thumbnail();
  KeyframeRecord k;
  k.id = id;
  k.floor = floor;
  k.step = step;
  k.pose = Pose2{x, y, yaw};
  k.hfov_rad = 79.0 * M_PI / 180.0;
  k.jpeg = jpeg;
  return k;
}

// The keyframe's camera (0.88 m up, level) sees a wall `wall_m` ahead at every pixel of an 80×60 depth.
inline KeyframeRecord facing_wall(KeyframeRecord k, double wall_m) {
  const testing::WallDepth wall;
  k.depth = KeyframeDepth{wall.width, wall.height, wall.fx(), wall.fx(), wall.cx(), wall.cy(), 0.88, 0.0,
                          wall.at(wall_m)};
  return k;
}

// The grid of the tests: origin (0, 0), 5 cm cells, so semantic cell (r, c) covers
// [0.4c, 0.4c + 0.4) × [0.4r, 0.4r + 0.4).
inline GridTransform test_grid() { return GridTransform{0.0, 0.0, 0.05}; }

// Every occupancy cell of the square [x0, x1) × [y0, y1).
inline std::vector<Cell> square(const GridTransform& g, double x0, double y0, double x1, double y1) {
  std::vector<Cell> out;
  const Cell a = g.world_to_cell(x0, y0);
  const Cell b = g.world_to_cell(x1 - 1e-9, y1 - 1e-9);
  for (int r = a.row; r <= b.row; ++r)
    for (int c = a.col; c <= b.col; ++c) out.push_back(Cell{r, c});
  return out;
}

// The occupancy cells inside a view wedge (apex at the pose, half-angle hfov/2, 0..range).
inline std::vector<Cell> view_wedge(const GridTransform& g, const Pose2& pose, double hfov, double range) {
  std::vector<Cell> out;
  const Cell a = g.world_to_cell(pose.x - range, pose.y - range);
  const Cell b = g.world_to_cell(pose.x + range, pose.y + range);
  for (int r = std::max(a.row, 0); r <= b.row; ++r) {
    for (int c = std::max(a.col, 0); c <= b.col; ++c) {
      const Eigen::Vector2d p = g.cell_center(Cell{r, c});
      const double d = distance(p.x(), p.y(), pose.x, pose.y);
      const double offset = wrap_angle(std::atan2(p.y() - pose.y, p.x() - pose.x) - pose.yaw);
      if (d <= range && std::abs(offset) <= hfov / 2) out.push_back(Cell{r, c});
    }
  }
  return out;
}

inline ObservationRecord observation(int floor, KeyframeId keyframe, std::vector<Cell> footprint,
                                     std::vector<RoomVote> votes = {}, std::vector<Sighting> objects = {}) {
  ObservationRecord o;
  o.floor = floor;
  o.keyframe_id = keyframe;
  o.grid = test_grid();
  o.footprint = std::move(footprint);
  o.room_votes = std::move(votes);
  o.objects = std::move(objects);
  return o;
}

}  // namespace fsnav::memory_store::fixtures
