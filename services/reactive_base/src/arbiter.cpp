#include "fsnav/reactive_base/arbiter.hpp"

namespace fsnav::reactive_base {

Authority arbitrate(const ArbiterInputs& in) {
  if (in.macro_pending) return Authority::RecoveryMacro;
  if (in.stairs_active) return Authority::StairFsm;
  if (in.confirmed_goal) return Authority::Goal;
  if (in.second_look) return Authority::SecondLook;
  if (in.persistent_target) return Authority::PersistentTarget;
  if (in.scan_pending) return Authority::Scan;
  if (in.frontier_available) return Authority::Frontier;
  return Authority::None;
}

const char* to_string(Authority authority) {
  switch (authority) {
    case Authority::RecoveryMacro: return "recovery_macro";
    case Authority::StairFsm: return "stair_fsm";
    case Authority::Goal: return "goal";
    case Authority::SecondLook: return "second_look";
    case Authority::PersistentTarget: return "persistent_target";
    case Authority::Frontier: return "frontier";
    case Authority::Scan: return "scan";
    case Authority::None: return "none";
  }
  return "?";
}

}  // namespace fsnav::reactive_base
