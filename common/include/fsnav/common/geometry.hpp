#pragma once
// Poses and the world<->cell transform of a floor grid (DESIGN.md §5: cell (r, c) covers
// x in [ox + c·res, ox + (c+1)·res), y in [oy + r·res, oy + (r+1)·res)).
#include <Eigen/Geometry>

#include <cmath>

namespace fsnav {

struct Pose2 {
  double x = 0;
  double y = 0;
  double yaw = 0;  // counter-clockwise from +x
};

inline double wrap_angle(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a < 0) a += 2.0 * M_PI;
  return a - M_PI;
}

inline Eigen::Isometry2d to_isometry(const Pose2& p) {
  Eigen::Isometry2d t = Eigen::Isometry2d::Identity();
  t.translate(Eigen::Vector2d(p.x, p.y));
  t.rotate(p.yaw);
  return t;
}

inline double distance(double ax, double ay, double bx, double by) { return std::hypot(ax - bx, ay - by); }

struct Cell {
  int row = 0;
  int col = 0;
  bool operator==(const Cell& o) const { return row == o.row && col == o.col; }
  bool operator!=(const Cell& o) const { return !(*this == o); }
  bool operator<(const Cell& o) const { return row != o.row ? row < o.row : col < o.col; }
};

struct GridTransform {
  double origin_x = 0;
  double origin_y = 0;
  double resolution = 0.05;

  Cell world_to_cell(double x, double y) const {
    return Cell{static_cast<int>(std::floor((y - origin_y) / resolution)),
                static_cast<int>(std::floor((x - origin_x) / resolution))};
  }
  Eigen::Vector2d cell_center(const Cell& c) const {
    return {origin_x + (c.col + 0.5) * resolution, origin_y + (c.row + 0.5) * resolution};
  }
  // The coarser grid whose cells are `factor`×`factor` blocks of this one (Π = ⌊Π_px/8⌋).
  GridTransform coarsened(int factor) const { return GridTransform{origin_x, origin_y, resolution * factor}; }
};

}  // namespace fsnav
