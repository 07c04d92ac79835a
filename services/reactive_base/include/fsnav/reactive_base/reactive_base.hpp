#pragma once
// The fast controller for one episode, free of DDS. Each step runs in two halves:
//   perceive(input)  maps, frontiers, detections, memory writes, gate requests, triggers;
//   (the caller publishes those, and may wait for gate verdicts and deliberator commands,
//    handing them in with resolve_gate() / apply_command())
//   decide()         arbiter and motion: the action of this step.
// Without any verdict or command the base behaves as the VLFM/ASCENT-style explorer alone.
//
// ReactiveBase is the coordinator: it owns the step's RobotState and the parts, each with one
// job (docs/reactive_base.md, "Parts"), and runs them in the step's order:
//   FloorMaps        the map: per-floor occupancy, value and object maps, floors, frontiers
//   GateRequests     goal detections through the verification gate (GateLedger inside)
//   MemoryWriter     keyframes and semantic observations for the coordinate memory
//   TriggerManager   detectors, tier 0, escalation, the answers to the triggers (TriggerAudit)
//   StairController  the stair and floor choice and the stair FSM
//   DecisionMaker    arbiter and motion (PathFollower, TargetSuppression, the ledger's second looks)
#include <cstdint>
#include <memory>
#include <vector>

#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/decision_maker.hpp"
#include "fsnav/reactive_base/floor_maps.hpp"
#include "fsnav/reactive_base/gate_requests.hpp"
#include "fsnav/reactive_base/memory_writer.hpp"
#include "fsnav/reactive_base/path_follower.hpp"
#include "fsnav/reactive_base/rgb_input.hpp"
#include "fsnav/reactive_base/robot_state.hpp"
#include "fsnav/reactive_base/stair_controller.hpp"
#include "fsnav/reactive_base/target_suppression.hpp"
#include "fsnav/reactive_base/trigger_manager.hpp"
#include "fsnav/reactive_base/types.hpp"

namespace fsnav::reactive_base {

class ReactiveBase {
 public:
  ReactiveBase(const ReactiveConfig& config, EpisodeContext episode);

  // With a gate, goal candidates wait for a verdict; without one they are fused at once.
  void set_gate_present(bool present) { p_->gate.set_gate_present(present); }
  PerceptionOutput perceive(const StepInput& input);
  void resolve_gate(uint32_t candidate_id, const GateAnswer& answer) { p_->gate.resolve(candidate_id, answer); }
  // The deliberator's answer to a trigger of this step.
  void apply_command(TriggerKind answered, const DeliberatorCommand& command);
  // The slow layer did not decide a trigger of this step (no deliberator, it was lost, it did
  // not answer in time): counted by cause; decide() applies the base's own answer to it.
  void note_fallback(FallbackCause cause) { p_->triggers.note_fallback(cause); }
  // Marks the step as spent waiting for the slow layer (shown in the trace).
  void note_deliberating() { p_->triggers.note_deliberating(); }
  Decision decide();
  // perceive + decide with no slow layer: what tests and reactive_only use.
  Decision step(const StepInput& input);

  // Read access for tests, the map renderer and the benchmark.
  const FloorState* floor(int index) const { return p_->maps.floor(index); }
  const FloorState& current_floor() const { return p_->maps.here(); }
  const SlowLayerCounters& counters() const { return p_->counters; }
  uint64_t ungated_fusions() const { return p_->gate.ungated_fusions(); }
  // Goal detections settled by a verdict the ledger kept (fused or dropped without a call).
  uint64_t verdicts_reused() const { return p_->gate.verdicts_reused(); }
  const GateLedger& gate_ledger() const { return p_->gate.ledger(); }
  uint64_t tier0_recoveries() const { return p_->triggers.tier0_recoveries(); }
  uint64_t mapped_collisions() const { return p_->maps.mapped_collisions(); }
  uint64_t detector_firings(TriggerKind kind) const { return p_->triggers.firings(kind); }
  // Every trigger of the episode, with the base's own answer to it and what became of it.
  const std::vector<TriggerOutcome>& trigger_outcomes() const { return p_->triggers.outcomes(); }
  // Every known floor: visited ones with their exploration, and the ones known only by a stair.
  std::vector<FloorSummary> floor_summaries() const { return p_->maps.floor_summaries(); }

 private:
  // A finite pose replaces the last one; false until there is one.
  bool take_pose(const StepInput& input, PerceptionOutput& out);
  void update_floor();
  // Goal detections to the gate (or the goal map), stair detections to the stair map; every
  // non-stair detection into `context`, the objects the memory hears of.
  void handle_detections(const StepInput& input, StepRgb& rgb, PerceptionOutput& out,
                         std::vector<ObjectSighting>& context);

  // The parts hold references to each other and to the robot's state, so they live together
  // on the heap: a ReactiveBase moves without moving them.
  struct Parts {
    Parts(const ReactiveConfig& config, EpisodeContext episode);
    Parts(const Parts&) = delete;
    Parts& operator=(const Parts&) = delete;

    ReactiveConfig config;
    EpisodeContext episode;
    RobotState robot;
    SlowLayerCounters counters;
    TargetSuppression suppression;
    FloorMaps maps;
    PathFollower path;
    StairController stairs;
    GateRequests gate;  // before the decision maker, which takes second looks from its ledger
    DecisionMaker decision;
    MemoryWriter memory;
    ImageBuffers images;  // the steps' decoded images and the JPEG handles
    TriggerManager triggers;
  };
  std::unique_ptr<Parts> p_;
};

}  // namespace fsnav::reactive_base
