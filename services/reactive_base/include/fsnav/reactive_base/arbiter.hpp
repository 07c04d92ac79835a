#pragma once
// The arbiter's fixed priority (DESIGN.md §4): recovery macro > stair FSM > detected goal
// or persistent deliberative target > reactive frontier. A persistent target, while valid,
// keeps the reactive frontier from preempting it.
namespace fsnav::reactive_base {

enum class Authority { RecoveryMacro, StairFsm, Goal, PersistentTarget, Frontier, Scan, None };

struct ArbiterInputs {
  bool macro_pending = false;
  bool stairs_active = false;
  bool confirmed_goal = false;
  bool persistent_target = false;  // valid: not reached, horizon not elapsed
  bool scan_pending = false;       // the initial 360° scan of a floor
  bool frontier_available = false;
};

Authority arbitrate(const ArbiterInputs& in);
const char* to_string(Authority authority);

}  // namespace fsnav::reactive_base
