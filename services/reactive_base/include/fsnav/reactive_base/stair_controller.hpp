#pragma once
// The stair and floor controller: which known stair to take to which floor, and the stair FSM
// that takes it (approach → climb until the floor changes). A stair whose attempt did not
// change the floor is failed on the floor it was tried from. The base's own answer to a floor
// stall (base_floor_choice) is here too: docs/reactive_base.md, "Floors".
#include <Eigen/Core>

#include <optional>
#include <set>
#include <vector>

#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/floor_maps.hpp"
#include "fsnav/reactive_base/path_follower.hpp"
#include "fsnav/reactive_base/robot_state.hpp"
#include "fsnav/reactive_base/types.hpp"

namespace fsnav::reactive_base {

class StairController {
 public:
  StairController(const ReactiveConfig& config, const RobotState& robot, FloorMaps& maps, PathFollower& path)
      : config_(config), robot_(robot), maps_(maps), path_(path) {}

  // Starts a stair run toward `wanted_floor`; without one, the nearest known stair to a floor
  // worth visiting. False when no stair qualifies.
  bool start(std::optional<int> wanted_floor);
  // The run's action this step, aiming at `target`; none when the run is out of time (fail()).
  std::optional<ActionKind> act(Eigen::Vector2d& target);
  // The run did not change the floor: the stair is failed on this floor.
  void fail();
  // A floor change ends the run (whichever way the robot arrived).
  void end_run() { run_ = StairRun{}; }

  bool active() const { return run_.phase != StairPhase::Idle; }
  bool climbing() const { return run_.phase == StairPhase::Climb; }
  // The floor the base would take known stairs to on a floor stall: the nearest one it has not
  // been on; failing that, when this floor has no frontier left or stalled by its gain with no
  // cue left, the nearest visited floor left for lack of a cue (floors on the way count by the
  // one they lead to). None while on a run.
  std::optional<int> base_floor_choice() const;
  // The floors this rule would take a stair toward now, the choices the slow layer's floor
  // decision is offered (docs/slow_layer.md, "Floor change"): every floor not visited yet that
  // a usable stair from here leads to, directly or through floors that gave up; a visited floor
  // left while area still came only when this floor may be left for it (as base_floor_choice).
  // Empty while on a run.
  std::set<int> open_floors() const;

 private:
  enum class StairPhase { Idle, Approach, Climb };
  struct StairRun {
    StairPhase phase = StairPhase::Idle;
    Eigen::Vector2d stair = Eigen::Vector2d::Zero();
    int from_floor = 0;
    int to_floor = 0;
    double climb_heading = 0;
    long phase_start = 0;
    std::optional<double> heading;  // a passage's: the heading onto the stair
    double approach_radius_m = 0;
    // A stair down only seen is approached by way of where it was seen from (StairLandmark::seen_from).
    std::optional<Eigen::Vector2d> via;
    // The pose before the climb's last forward move, and that move's step: what the move felt.
    std::optional<Pose3> move_from;
    long move_step = -1;
  };
  // Stairs an attempt did not change the floor by, on the floor they were tried from (floors
  // share x and y: a stair below one tried upstairs is another stair).
  struct FailedStair {
    int floor;
    Eigen::Vector2d position;
  };

  // A climb's forward move that was blocked but slid along a slope turns the climb along it:
  // up the slope toward a floor above, down it toward one below.
  void follow_felt_slope();
  // The approach: by way of `via` when there is one, then to the stair; true once there.
  std::optional<ActionKind> approach(bool& arrived);
  // A floor not visited, not exhausted, or with a known stair on to one that is (not via `seen`).
  bool worth_visiting(int index, std::set<int>& seen) const;
  // An attempt at a stair near `position`, on this floor, did not change the floor.
  bool stair_failed(const Eigen::Vector2d& position) const;
  // How a floor ranks as a destination of the base's floor choice (lower is better), through
  // the floors it leads to and not via `seen`; none when it is no destination.
  std::optional<int> floor_rank(int index, std::set<int>& seen) const;
  // Whether this floor may be left for a visited floor (base_floor_choice's return rule).
  bool may_return() const;
  // Adds to `open` the floors reached through `index` that open_floors offers (not via `seen`).
  void collect_open(int index, bool may_return, std::set<int>& seen, std::set<int>& open) const;

  const ReactiveConfig& config_;
  const RobotState& robot_;
  FloorMaps& maps_;
  PathFollower& path_;
  StairRun run_;
  std::vector<FailedStair> failed_stairs_;
};

}  // namespace fsnav::reactive_base
