#pragma once
// The robot's discrete motion (DESIGN.md §3): 0.25 m forward, 30° turns, ±30° camera tilt.
// The centre stays on navigable cells; a blocked step slides along the boundary and counts
// one collision; stair ramps change floor and z.
#include "fsnav/building/building.hpp"

namespace fsnav::sim_bridge {

// Same order as fsnav_msg_ActionKind in the IDL.
enum class Action { Stop, MoveForward, TurnLeft, TurnRight, LookUp, LookDown };
const char* to_string(Action action);

struct MotionParams {
  double forward_m = 0.25;
  double turn_rad = 30.0 * M_PI / 180.0;
  double tilt_step_rad = 30.0 * M_PI / 180.0;
  double tilt_min_rad = -60.0 * M_PI / 180.0;
  double tilt_max_rad = 30.0 * M_PI / 180.0;
  double substep_m = 0.01;  // resolution of the swept test along a step
};

struct AgentState {
  int floor = 0;
  double x = 0, y = 0, z = 0;
  double yaw = 0;
  double tilt = 0;  // positive looks up
  unsigned long collisions = 0;
  double path_length_m = 0;  // horizontal distance actually travelled
};

struct StepOutcome {
  bool collided = false;
  double moved_m = 0;
  bool changed_floor = false;
};

class Motion {
 public:
  Motion(const building::Building& building, MotionParams params = {});

  // The robot's centre may stand here (navigable on that floor).
  bool walkable(int floor, double x, double y) const;
  // Places the robot: floor and z from the stairs it may stand on. False when not walkable.
  bool place(AgentState& state, int floor, double x, double y, double yaw) const;
  StepOutcome apply(AgentState& state, Action action) const;
  const MotionParams& params() const { return params_; }

 private:
  // Moves along (dx, dy) in substeps until blocked; returns the distance covered.
  double sweep(AgentState& state, double dx, double dy) const;
  // Floor and z from the stair ramp under (x, y), if any.
  void settle(AgentState& state) const;

  const building::Building& building_;
  MotionParams params_;
};

}  // namespace fsnav::sim_bridge
