#pragma once
// The base's map: one FloorState per floor (occupancy, value map, goal and stair object maps,
// frontiers), which floor the robot is on (FloorPlanes, from the pose's z), the stairs it has
// walked between floors, and the obstacles its blocked moves revealed. Everything that writes
// into the maps is here; what the robot does with them is not.
#include <Eigen/Core>

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <vector>

#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/floor_planes.hpp"
#include "fsnav/reactive_base/floor_state.hpp"
#include "fsnav/reactive_base/robot_state.hpp"
#include "fsnav/reactive_base/target_suppression.hpp"
#include "fsnav/reactive_base/travel_distance.hpp"
#include "fsnav/reactive_base/types.hpp"
#include "fsnav/reactive_base/view_scan.hpp"

namespace fsnav::reactive_base {

class FloorMaps {
 public:
  FloorMaps(const ReactiveConfig& config, const RobotState& robot) : config_(config), robot_(robot), planes_(config.floors) {}

  // Puts the robot on the floor of its pose (a new floor gets new maps, a floor change walked
  // records the stair on both floors). True when the floor changed, the episode's first floor
  // included: what the robot was heading for lies on the floor it left.
  bool update_floor(ActionKind last_action);
  // The robot stands on its floor's plane: off it, on a stair, the view would map the floor
  // itself as obstacle (or the floor it is heading for), so the view is not mapped.
  bool on_floor_plane() const;
  // Maps the depth into occupancy, the image-text score into the value map and, for a frame
  // without a goal candidate, the close cells into the searched map; the cells seen.
  std::vector<VisibleCell> map_view(const StepInput& input, bool shows_goal_candidate);
  // Maps what blocked the last forward move (the depth misses what is nearer than its
  // minimum): true when cells became obstacle, so a path through them is stale.
  bool map_collision(const StepInput& input, double attempted_yaw, const Eigen::Vector2d& from,
                     ActionKind last_action, bool climbing);
  // The robot stands there: its footprint is free whatever the depth said.
  void mark_footprint();
  // This floor's frontiers, tracked, valued and without the suppressed ones.
  void update_frontiers(uint32_t keyframe_id, const TargetSuppression& suppression);

  int index() const { return floor_index_; }
  FloorState& here() { return *floors_.at(floor_index_); }
  const FloorState& here() const { return *floors_.at(floor_index_); }
  // Floor `index`, none when the robot has not been there.
  const FloorState* floor(int index) const;
  FloorState* floor(int index);
  bool empty() const { return floors_.empty(); }
  // The last blocked forward move (whether mapped or not) and how many were mapped.
  bool last_forward_blocked() const { return last_forward_blocked_; }
  uint64_t mapped_collisions() const { return mapped_collisions_; }

  // Every known floor: visited ones with their exploration, and the ones known only by a stair.
  std::vector<FloorSummary> floor_summaries() const;
  std::vector<FrontierSummary> frontier_summaries() const;
  // The floors visited and the ones known only by a stair seen or taken.
  std::set<int> known_floors() const;
  // Some known floor (the far end of a stair seen or taken) has not been stood on.
  bool unvisited_floor_known() const { return unvisited_among(known_floors()); }
  // Some floor of `known` (known_floors(), computed once by a caller that needs both) has not
  // been stood on.
  bool unvisited_among(const std::set<int>& known) const;
  // The stair search (docs/reactive_base.md, "Looking for stairs"): the robot has been on `f`
  // for a floor-stall window, `f` shows no frontier at the cue level, and no floor beyond the
  // visited ones is known.
  bool in_stair_search(const FloorState& f) const;

 private:
  // The stair just taken, as a passage on both floors: from the last level point on the floor
  // left to the first level point on the floor reached.
  void record_passages(int from_floor, int to_floor);
  // The obstacle segment across `attempted_yaw` ahead of the robot; true when a cell changed.
  bool mark_blocked_heading(double attempted_yaw);
  // Each frontier's distance from the robot: the walk over the map (frontiers.walk_distance)
  // or the straight line; a frontier the walk cannot reach keeps the straight line.
  void measure_frontier_distances(FloorState& f);

  const ReactiveConfig& config_;
  const RobotState& robot_;
  std::map<int, std::unique_ptr<FloorState>> floors_;
  int floor_index_ = 0;
  FloorPlanes planes_;
  Eigen::Vector2d last_level_position_ = Eigen::Vector2d::Zero();  // where the robot last stood level on its floor
  ViewScan view_;  // the step's view, kept so that its buffers serve the next step's
  TravelDistances travel_;  // the step's walk distances, its buffers kept likewise

  std::optional<uint64_t> last_collisions_;
  uint64_t mapped_collisions_ = 0;
  int blocked_in_place_ = 0;  // blocked forward moves in a row that left the robot where it was
  bool last_forward_blocked_ = false;  // the last step's forward move hit something
};

}  // namespace fsnav::reactive_base
