#pragma once
// The trigger manager: runs the detectors each step and decides what a detection becomes.
//   - A contact stall or no displacement first gets tier 0 (the pursued frontier suppressed,
//     a replan; no call). A second stall within `behaviour.escalation_window` steps, or no net
//     displacement `triggers.displacement_window` steps after tier 0, escalates: a trigger for
//     the slow layer when the re-trigger gap allows, the base's own recovery otherwise.
//   - A distant frontier at a frontier choice and frontier exhaustion (rescan) are raised while
//     the base explores (no macro, stairs, scan, known goal or target); a floor stall also while
//     it pursues the slow layer's chosen frontier (the target).
// It keeps the step's raised and answered triggers, applies the base's own answer to those the
// slow layer did not decide, and the audit's record of every trigger (TriggerAudit).
#include <Eigen/Core>

#include <array>
#include <optional>
#include <vector>

#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/decision_maker.hpp"
#include "fsnav/reactive_base/floor_maps.hpp"
#include "fsnav/reactive_base/memory_writer.hpp"
#include "fsnav/reactive_base/robot_state.hpp"
#include "fsnav/reactive_base/stair_controller.hpp"
#include "fsnav/reactive_base/trigger_audit.hpp"
#include "fsnav/reactive_base/triggers.hpp"
#include "fsnav/reactive_base/types.hpp"

namespace fsnav::reactive_base {

class TriggerManager {
 public:
  // The parts it reads, and the ones it acts on: tier 0 and the base's recovery (`decision`),
  // the base's floor choice (`stairs`).
  struct Parts {
    FloorMaps& maps;
    StairController& stairs;
    DecisionMaker& decision;
    const MemoryWriter& memory;
  };
  TriggerManager(const ReactiveConfig& config, const EpisodeContext& episode, const RobotState& robot,
                 SlowLayerCounters& counters, Parts parts);

  // A new step: nothing raised, answered or waited for yet.
  void begin_step();
  // Runs the detectors on this step's input; the triggers raised go into `out.triggers`.
  void detect(const StepInput& input, PerceptionOutput& out);
  // Counts the command's calls and records its answer; false when it is a fallback (counted as
  // one): then the base's own answer applies.
  bool take_command(TriggerKind answered, const DeliberatorCommand& command);
  // The slow layer did not decide a trigger of this step: counted by cause.
  void note_fallback(FallbackCause cause);
  void note_deliberating() { deliberated_ = true; }
  // The base's own answer to every trigger of this step the slow layer did not answer.
  void apply_unanswered();

  const std::vector<TriggerKind>& raised() const { return raised_; }
  bool deliberated() const { return deliberated_; }
  const std::vector<TriggerOutcome>& outcomes() const { return audit_.outcomes(); }
  uint64_t firings(TriggerKind kind) const { return firings_[static_cast<size_t>(kind)]; }
  uint64_t tier0_recoveries() const { return tier0_recoveries_; }

 private:
  void detect_stalls(const StepInput& input, PerceptionOutput& out);
  void detect_exploration_triggers(PerceptionOutput& out);
  void detect_frontier_triggers(FloorState& f, PerceptionOutput& out);
  void detect_floor_stall(FloorState& f, PerceptionOutput& out);
  void on_stall(TriggerKind kind, PerceptionOutput& out);
  void escalate(TriggerKind kind, PerceptionOutput& out);
  void emit(TriggerKind kind, PerceptionOutput& out);
  void count_firing(TriggerKind kind) { ++firings_[static_cast<size_t>(kind)]; }
  // The base's own answer to a trigger, in the audit's words.
  void describe_base_choice(TriggerOutcome& outcome) const;

  const ReactiveConfig& config_;
  const EpisodeContext& episode_;
  const RobotState& robot_;
  SlowLayerCounters& counters_;
  Parts parts_;
  ContactStallDetector contact_;
  DisplacementDetector displacement_;
  RetriggerGate retrigger_;

  // The last tier 0 not yet escalated or outgrown: when, where and for what.
  std::optional<long> last_tier0_step_;
  Eigen::Vector2d tier0_position_ = Eigen::Vector2d::Zero();
  TriggerKind tier0_kind_ = TriggerKind::ContactStall;

  std::vector<TriggerKind> raised_;    // this step's triggers
  std::vector<TriggerKind> answered_;  // those a command answered (or the base, once applied)
  bool deliberated_ = false;
  TriggerAudit audit_;
  std::array<uint64_t, 5> firings_{};
  uint64_t tier0_recoveries_ = 0;
};

}  // namespace fsnav::reactive_base
