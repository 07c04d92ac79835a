#pragma once
// Geodesic distances over the navigable masks (8-connected, multi-floor through stair
// ramps), exact grid segment traversal, and the view points of an object instance
// (the data README's visibility rule).
#include <functional>
#include <limits>
#include <vector>

#include "fsnav/building/building.hpp"

namespace fsnav::sim_bridge {

inline constexpr float kUnreachable = std::numeric_limits<float>::infinity();
// The camera height the visibility rule tests boxes against (DESIGN.md §5).
inline constexpr double kCameraHeightM = 0.88;

struct FloorCell {
  int floor = 0;
  Cell cell;
};

// Geodesic distance in metres from a set of sources to every navigable cell of every floor.
class DistanceField {
 public:
  DistanceField() = default;
  explicit DistanceField(const building::Building& building);

  float at(int floor, const Cell& cell) const;
  float at_world(int floor, double x, double y) const;
  float& ref(size_t floor_position, size_t cell_index) { return distances_[floor_position][cell_index]; }
  const building::Building* building() const { return building_; }

 private:
  const building::Building* building_ = nullptr;
  std::vector<std::vector<float>> distances_;  // per floor position, row-major
};

// Dijkstra from `sources` (distance 0) over navigable cells: 8 neighbours without cutting
// corners, plus zero-length links between the two floors of a stair at every footprint cell
// navigable on both (the ramp itself is navigable on both floors).
DistanceField geodesic_field(const building::Building& building, const std::vector<FloorCell>& sources);

// Calls `visit(row, col)` for every cell the segment a→b enters; through a grid corner
// all four cells count. Stops early when `visit` returns false; returns false then.
bool for_each_cell_on_segment(const GridTransform& grid, double ax, double ay, double bx, double by,
                              const std::function<bool(int, int)>& visit);

// Whether a cell stops a line of sight at camera height: off the map, solid, or inside a box
// whose z span holds the camera height (a box of `see_through`, the object looked at, does not).
bool blocks_sight(const building::Building& building, const building::Floor& floor, int row, int col,
                  const std::vector<int>& see_through = {});

// A point on the edge of what it names (a frontier on the boundary of the robot's map, with
// its pose error) may share a cell with the wall beside it: cells this close to it do not hide
// it (the oracle's line of sight and the recall audit).
inline constexpr double kSightTargetSlackM = 0.15;

// Whether a camera at (ax, ay) on `floor` sees the point (bx, by) at camera height: no cell
// the segment enters stops sight, except those whose centre lies within `target_slack_m` of
// the point (the point may sit on the edge of what it names: a frontier, an object's face).
bool line_of_sight(const building::Building& building, const building::Floor& floor, double ax, double ay, double bx, double by,
                   double target_slack_m);

// Objects that are one object with `object_index`: boxes of its category that touch it,
// transitively (the pieces of one split blob).
std::vector<int> object_group(const building::Building& building, size_t object_index);

// Navigable cells within `max_distance_m` of the box from whose centre a segment reaches
// the centre of an exposed cell of the box, entering no solid cell and no box of another
// object whose z span holds the camera height.
std::vector<Cell> view_points(const building::Building& building, size_t object_index, double max_distance_m = 1.0);

// View points of every instance of `category`, and the geodesic field from them.
struct GoalField {
  std::vector<FloorCell> view_points;
  std::vector<size_t> instances_with_view_points;
  DistanceField distance;
  bool reachable_from(int floor, double x, double y) const;
};
GoalField goal_field(const building::Building& building, const std::string& category, double success_distance_m = 1.0);

// The success region of SemExp's Gibson ObjectNav rule (Object-Goal-Navigation,
// envs/habitat/objectgoal_env.py: the category's footprint dilated by a disk of
// `success_distance` and reached through traversable space): every navigable cell whose
// centre lies within `success_distance_m` of a box of `category`, on the box's floor. No
// line-of-sight condition.
std::vector<FloorCell> footprint_region(const building::Building& building, const std::string& category,
                                        double success_distance_m = 1.0);

}  // namespace fsnav::sim_bridge
