#pragma once
// Floors from the robot's own height (issue 21, part 3). The base keeps floors apart by
// clustering its pose's z into planes, never by the simulator's floor index:
//   - the first pose opens the first plane;
//   - a level forward move (the robot travelled and its z changed by no more than
//     `level_slope` of that travel: a floor, not a stair) settles the robot on the known
//     plane within `gap_m` of its z, or opens a new plane when every known plane is farther;
//   - a move on a slope (a stair, a ramp) keeps the plane the robot was on, so a climb does
//     not leave the floor half way up and an arrival is judged where the robot stands.
// A plane's label is its height in storeys above the odometry frame's origin,
// lround(z / storey_height_m), moved on to the next free label in the direction of travel
// when that one is taken. In the sim the odometry frame is the building's, so labels are the
// building's floor numbers (0 = the ground floor).
#include <optional>
#include <vector>

#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/types.hpp"

namespace fsnav::reactive_base {

struct FloorPlane {
  int label = 0;
  double z = 0;  // the robot's z where it first stood level on it
};

class FloorPlanes {
 public:
  explicit FloorPlanes(const FloorConfig& config) : config_(config) {}

  // The plane the robot is on after moving to `pose`; `moved_forward`: the last action was a
  // forward move (a turn or a blocked move says nothing about the floor's slope).
  int update(const Pose3& pose, bool moved_forward);
  const std::vector<FloorPlane>& planes() const { return planes_; }
  int current() const { return current_; }
  // The last update was a level forward move (or the first pose): the robot stands on its floor.
  bool level() const { return level_; }
  // How far `z` is above the plane the robot is on (negative: below it).
  double height_above_plane(double z) const;

 private:
  bool level_move(const Pose3& pose, bool moved_forward) const;
  const FloorPlane* known_plane_near(double z) const;
  int open_plane(double z);

  FloorConfig config_;
  std::vector<FloorPlane> planes_;
  std::optional<Pose3> last_pose_;
  int current_ = 0;
  bool level_ = false;
};

}  // namespace fsnav::reactive_base
