#include "fsnav/sim_bridge/motion.hpp"

#include <algorithm>
#include <cmath>

#include "fsnav/common/geometry.hpp"

namespace fsnav::sim_bridge {

const char* to_string(Action action) {
  switch (action) {
    case Action::Stop: return "STOP";
    case Action::MoveForward: return "MOVE_FORWARD";
    case Action::TurnLeft: return "TURN_LEFT";
    case Action::TurnRight: return "TURN_RIGHT";
    case Action::LookUp: return "LOOK_UP";
    case Action::LookDown: return "LOOK_DOWN";
  }
  return "UNKNOWN";
}

Motion::Motion(const building::Building& building, MotionParams params) : building_(building), params_(params) {}

bool Motion::walkable(int floor, double x, double y) const {
  const building::Floor* f = building_.floor(floor);
  return f && f->navigable_at(x, y);
}

bool Motion::place(AgentState& state, int floor, double x, double y, double yaw) const {
  if (!walkable(floor, x, y)) return false;
  state = AgentState{};
  state.floor = floor;
  state.x = x, state.y = y, state.yaw = wrap_angle(yaw);
  settle(state);
  return true;
}

void Motion::settle(AgentState& state) const {
  state.z = building_.floor(state.floor)->elevation_m;
  for (const building::Stair& s : building_.stairs) {
    if (state.floor != s.lower_floor && state.floor != s.upper_floor) continue;
    if (!s.contains(state.x, state.y)) continue;
    const double t = std::clamp(s.along(state.x, state.y), 0.0, 1.0);
    const double z0 = building_.floor(s.lower_floor)->elevation_m, z1 = building_.floor(s.upper_floor)->elevation_m;
    // The floor switches half way up the ramp; z follows the ramp continuously.
    state.floor = t < 0.5 ? s.lower_floor : s.upper_floor;
    state.z = z0 + t * (z1 - z0);
    return;
  }
}

double Motion::sweep(AgentState& state, double dx, double dy) const {
  const double length = std::hypot(dx, dy);
  if (length <= 0) return 0;
  const int steps = std::max(1, static_cast<int>(std::ceil(length / params_.substep_m)));
  double covered = 0;
  for (int i = 1; i <= steps; ++i) {
    AgentState next = state;
    next.x += dx / steps;
    next.y += dy / steps;
    if (!walkable(next.floor, next.x, next.y)) break;
    settle(next);
    state = next;
    covered = length * i / steps;
  }
  return covered;
}

StepOutcome Motion::apply(AgentState& state, Action action) const {
  StepOutcome outcome;
  switch (action) {
    case Action::Stop: break;
    case Action::TurnLeft: state.yaw = wrap_angle(state.yaw + params_.turn_rad); break;
    case Action::TurnRight: state.yaw = wrap_angle(state.yaw - params_.turn_rad); break;
    case Action::LookUp: state.tilt = std::min(params_.tilt_max_rad, state.tilt + params_.tilt_step_rad); break;
    case Action::LookDown: state.tilt = std::max(params_.tilt_min_rad, state.tilt - params_.tilt_step_rad); break;
    case Action::MoveForward: {
      const int floor_before = state.floor;
      const double x0 = state.x, y0 = state.y;
      const double dx = params_.forward_m * std::cos(state.yaw), dy = params_.forward_m * std::sin(state.yaw);
      const double straight = sweep(state, dx, dy);
      if (straight < params_.forward_m - 1e-9) {
        outcome.collided = true;
        ++state.collisions;
        // Slide: spend the rest of the step along the axis the heading favours, then the other.
        const double rest = 1.0 - straight / params_.forward_m;
        const bool x_first = std::abs(dx) >= std::abs(dy);
        if (sweep(state, x_first ? dx * rest : 0, x_first ? 0 : dy * rest) < 1e-9)
          sweep(state, x_first ? 0 : dx * rest, x_first ? dy * rest : 0);
      }
      outcome.moved_m = std::hypot(state.x - x0, state.y - y0);
      state.path_length_m += outcome.moved_m;
      outcome.changed_floor = state.floor != floor_before;
      break;
    }
  }
  return outcome;
}

}  // namespace fsnav::sim_bridge
