#pragma once
// The arbiter's fixed priority (DESIGN.md §4): recovery macro > stair FSM > detected goal
// or persistent deliberative target > reactive frontier. A persistent target, while valid,
// keeps the reactive frontier from preempting it. A second look at an unsure veto (the gate
// ledger's) ranks with the goal, after it: a possible goal a few metres away.
namespace fsnav::reactive_base {

enum class Authority { RecoveryMacro, StairFsm, Goal, SecondLook, PersistentTarget, Frontier, Scan, None };

struct ArbiterInputs {
  bool macro_pending = false;
  bool stairs_active = false;
  bool confirmed_goal = false;
  bool second_look = false;        // an instance an unsure veto dropped is near
  bool persistent_target = false;  // valid: not reached, horizon not elapsed
  bool scan_pending = false;       // the initial 360° scan of a floor
  bool frontier_available = false;
};

Authority arbitrate(const ArbiterInputs& in);
const char* to_string(Authority authority);

}  // namespace fsnav::reactive_base
