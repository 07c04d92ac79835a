#include "fsnav/reactive_base/types.hpp"

#include "fsnav/common/fallback_causes.hpp"

namespace fsnav::reactive_base {

const char* to_string(ActionKind kind) {
  switch (kind) {
    case ActionKind::Stop: return "STOP";
    case ActionKind::MoveForward: return "MOVE_FORWARD";
    case ActionKind::TurnLeft: return "TURN_LEFT";
    case ActionKind::TurnRight: return "TURN_RIGHT";
    case ActionKind::LookUp: return "LOOK_UP";
    case ActionKind::LookDown: return "LOOK_DOWN";
  }
  return "?";
}

const char* to_string(TriggerKind kind) {
  switch (kind) {
    case TriggerKind::ContactStall: return "contact_stall";
    case TriggerKind::NoDisplacement: return "no_displacement";
    case TriggerKind::DistantFrontier: return "distant_frontier";
    case TriggerKind::FrontierExhaustion: return "frontier_exhaustion";
    case TriggerKind::FloorStall: return "floor_stall";
  }
  return "?";
}

const char* to_string(ControlMode mode) {
  switch (mode) {
    case ControlMode::Scan: return "scan";
    case ControlMode::Frontier: return "frontier";
    case ControlMode::Goal: return "goal";
    case ControlMode::PersistentTarget: return "persistent_target";
    case ControlMode::Recovery: return "recovery";
    case ControlMode::Stairs: return "stairs";
    case ControlMode::Deliberating: return "deliberating";
    case ControlMode::Stopped: return "stopped";
  }
  return "?";
}

const char* to_string(TriggerResolution resolution) {
  switch (resolution) {
    case TriggerResolution::Unanswered: return "unanswered";
    case TriggerResolution::Command: return "command";
    case TriggerResolution::Fallback: return "fallback";
  }
  return "?";
}

const char* to_string(FallbackCause cause) {
  const auto index = static_cast<size_t>(cause);
  return index < msg::kFallbackCauseNames.size() ? msg::kFallbackCauseNames[index] : "?";
}

}  // namespace fsnav::reactive_base
