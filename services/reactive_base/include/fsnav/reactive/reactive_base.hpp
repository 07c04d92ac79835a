#pragma once
// The fast controller for one episode, free of DDS. Each step runs in two halves:
//   perceive(input)  maps, frontiers, detections, memory writes, gate requests, triggers;
//   (the caller publishes those, and may wait for gate verdicts and deliberator commands,
//    handing them in with resolve_gate() / apply_command())
//   decide()         arbiter and motion: the action of this step.
// Without any verdict or command the base behaves as the VLFM/ASCENT-style explorer alone.
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "fsnav/common/image.hpp"
#include "fsnav/reactive/arbiter.hpp"
#include "fsnav/reactive/config.hpp"
#include "fsnav/reactive/floor_planes.hpp"
#include "fsnav/reactive/floor_stall.hpp"
#include "fsnav/reactive/floor_state.hpp"
#include "fsnav/reactive/gate_ledger.hpp"
#include "fsnav/reactive/planner.hpp"
#include "fsnav/reactive/triggers.hpp"
#include "fsnav/reactive/types.hpp"

namespace fsnav::reactive {

class ReactiveBase {
 public:
  ReactiveBase(const ReactiveConfig& config, EpisodeContext episode);

  // With a gate, goal candidates wait for a verdict; without one they are fused at once.
  void set_gate_present(bool present) { gate_present_ = present; }
  PerceptionOutput perceive(const StepInput& input);
  void resolve_gate(uint32_t candidate_id, GateOutcome outcome);
  // The deliberator's answer to a trigger of this step.
  void apply_command(TriggerKind answered, const DeliberatorCommand& command);
  // The slow layer did not decide a trigger of this step (no deliberator, it was lost, it did
  // not answer in time): counted by cause; decide() applies the base's own answer to it.
  void note_fallback(FallbackCause cause);
  // Marks the step as spent waiting for the slow layer (shown in the trace).
  void note_deliberating() { deliberated_ = true; }
  Decision decide();
  // perceive + decide with no slow layer: what tests and reactive_only use.
  Decision step(const StepInput& input);

  // Read access for tests, the map renderer and the benchmark.
  const FloorState* floor(int index) const;
  const FloorState& current_floor() const { return *floors_.at(floor_index_); }
  const Counters& counters() const { return counters_; }
  uint64_t ungated_fusions() const { return ungated_fusions_; }
  // Goal detections settled by a verdict the ledger kept (fused or dropped without a call).
  uint64_t verdicts_reused() const { return verdicts_reused_; }
  const GateLedger& gate_ledger() const { return ledger_; }
  uint64_t tier0_recoveries() const { return tier0_recoveries_; }
  uint64_t mapped_collisions() const { return mapped_collisions_; }
  uint64_t detector_firings(TriggerKind kind) const { return firings_[static_cast<size_t>(kind)]; }
  // Every trigger of the episode, with the base's own answer to it and what became of it.
  const std::vector<TriggerOutcome>& trigger_outcomes() const { return outcomes_; }

 private:
  struct PendingCandidate {
    std::vector<Eigen::Vector3d> points;
    float score;
    int floor;
  };
  struct Suppression {
    Eigen::Vector2d centre;
    double radius_m;
    long until_step;  // LONG_MAX: until re-enabled
    int floor;
  };
  struct PersistentTarget {
    Eigen::Vector2d position;
    int floor;
    long until_step;
  };
  enum class StairPhase { Idle, Approach, Climb };
  struct StairRun {
    StairPhase phase = StairPhase::Idle;
    Eigen::Vector2d stair = Eigen::Vector2d::Zero();
    int from_floor = 0;
    double climb_heading = 0;
    long phase_start = 0;
    std::optional<double> heading;  // a passage's: the heading onto the stair
    double approach_radius_m = 0;
    // A stair down only seen is approached by way of where it was seen from (StairLandmark::seen_from).
    std::optional<Eigen::Vector2d> via;
  };

  // perceive() parts
  void switch_floor_if_needed();
  // The stair just taken, as a passage on both floors: from the last level point on the floor
  // left to the first level point on the floor reached.
  void record_passages(int from_floor, int to_floor);
  void map_view(const StepInput& input, PerceptionOutput& out, std::vector<VisibleCell>& visible);
  void map_collision(const StepInput& input, double attempted_yaw, const Eigen::Vector2d& from);
  void handle_detections(const StepInput& input, PerceptionOutput& out, std::vector<ObjectSighting>& context);
  // A goal detection with the gate present: fused or dropped on a kept verdict, or a request.
  void gate_goal_detection(const StepInput& input, const DetectionInput& d, const std::vector<Eigen::Vector3d>& points,
                           const Eigen::Vector3d& centroid, PerceptionOutput& out, std::optional<Image>& rgb,
                           bool& rgb_tried, int& requests);
  void update_frontiers();
  void write_memory(const StepInput& input, const std::vector<VisibleCell>& visible,
                    const std::vector<ObjectSighting>& context, PerceptionOutput& out);
  void detect_triggers(const StepInput& input, PerceptionOutput& out);
  void emit(TriggerKind kind, PerceptionOutput& out);
  void on_stall(TriggerKind kind, PerceptionOutput& out);
  void escalate(TriggerKind kind, PerceptionOutput& out);

  // decide() parts
  ActionKind act(Authority authority, ControlMode& mode, StopReason& reason, Eigen::Vector2d& target);
  // Replans when the goal moved by more than `goal_tolerance_m`, every replan_interval
  // steps, or when the path runs into a new obstacle.
  std::optional<ActionKind> go_to(const Eigen::Vector2d& goal, double radius_m, double goal_tolerance_m = 0.1);
  std::optional<ActionKind> act_goal(Eigen::Vector2d& target, StopReason& reason);
  std::optional<ActionKind> act_frontier(Eigen::Vector2d& target);
  std::optional<ActionKind> act_stairs(Eigen::Vector2d& target);
  // Without a wanted floor: the nearest known stair to a floor worth visiting.
  bool start_stairs(std::optional<int> wanted_floor);
  // A floor not visited, not exhausted, or with a known stair on to one that is (not via `seen`).
  bool worth_visiting(int index, std::set<int>& seen) const;
  void fail_stairs();
  // An attempt at a stair near `position`, on this floor, did not change the floor.
  bool stair_failed(const Eigen::Vector2d& position) const;
  void queue_base_recovery();
  // The heading (world frame) the base's own recovery would take now: the longest clear run
  // in its map among the directions not tried in this stall.
  double base_recovery_heading() const;
  // The floor the base would take known stairs to on a floor stall: the nearest one it has not
  // been on; failing that, after a stall by gain or frontiers, the nearest visited floor left
  // for lack of a cue (floors on the way count by the one they lead to).
  std::optional<int> base_floor_choice() const;
  // How a floor ranks as a destination of the base's floor choice (lower is better), through
  // the floors it leads to and not via `seen`; none when it is no destination.
  std::optional<int> floor_rank(int index, std::set<int>& seen) const;
  // The audit's words for the base's answer to a trigger and for a command's answer.
  void describe_base_choice(TriggerOutcome& outcome) const;
  void describe_command(TriggerOutcome& outcome, const DeliberatorCommand& command) const;
  std::string heading_words(double world_heading) const;
  // The first trigger of this step not resolved yet (of `kind`, when given): the slow layer
  // answers a step's triggers one after the other, in the order they were raised.
  TriggerOutcome* unresolved_outcome(std::optional<TriggerKind> kind);
  // The frontier the base follows, while it exists and is not reached.
  const Frontier* followed_frontier() const;
  void queue_escape(const DeliberatorCommand& command);
  void apply_unanswered_triggers();

  bool suppressed(const Eigen::Vector2d& p) const;
  void suppress(const Eigen::Vector2d& p, double radius_m, long until_step);
  bool persistent_valid() const;
  bool in_view(const ObjectInstance& instance) const;
public:
  // Every known floor: visited ones with their exploration, and the ones known only by a stair.
  std::vector<FloorSummary> floor_summaries() const;

 private:
  std::vector<FrontierSummary> frontier_summaries() const;
  // The floors visited and the ones known only by a stair seen or taken.
  std::set<int> known_floors() const;
  FloorState& here() { return *floors_.at(floor_index_); }
  Eigen::Vector2d position() const { return {pose_.x, pose_.y}; }

  ReactiveConfig config_;
  EpisodeContext episode_;
  Planner planner_;
  ContactStallDetector contact_;
  DisplacementDetector displacement_;
  RetriggerGate retrigger_;

  std::map<int, std::unique_ptr<FloorState>> floors_;
  int floor_index_ = 0;
  Pose3 pose_;
  long step_ = -1;
  bool have_pose_ = false;
  double hfov_rad_ = 1.38;
  double max_depth_m_ = 5.0;

  // Motion state
  std::deque<ActionKind> macro_;
  std::optional<Frontier> frontier_target_;
  std::optional<PersistentTarget> persistent_;
  std::optional<Path> path_;
  Eigen::Vector2d path_goal_ = Eigen::Vector2d::Zero();
  long path_step_ = -1000;
  ActionKind last_action_ = ActionKind::TurnLeft;
  std::optional<uint64_t> last_collisions_;
  uint64_t mapped_collisions_ = 0;
  int blocked_in_place_ = 0;  // blocked forward moves in a row that left the robot where it was
  bool last_forward_blocked_ = false;  // the last step's forward move hit something
  StairRun stairs_;
  Eigen::Vector2d last_level_position_ = Eigen::Vector2d::Zero();  // where the robot last stood level on its floor
  // Stairs an attempt did not change the floor by, on the floor they were tried from (floors
  // share x and y: a stair below one tried upstairs is another stair).
  struct FailedStair {
    int floor;
    Eigen::Vector2d position;
  };
  std::vector<FailedStair> failed_stairs_;
  std::vector<Suppression> suppressions_;
  std::optional<long> last_tier0_step_;
  Eigen::Vector2d tier0_position_ = Eigen::Vector2d::Zero();
  TriggerKind tier0_kind_ = TriggerKind::ContactStall;
  std::vector<float> tried_headings_;
  bool goal_unreachable_ = false;

  // Triggers of this step, and those the slow layer answered
  std::vector<TriggerKind> raised_;
  std::vector<TriggerKind> answered_;
  bool deliberated_ = false;
  bool exhaustion_answered_ = false;
  std::vector<TriggerOutcome> outcomes_;  // the episode's triggers, for the audit

  // Gate and memory
  bool gate_present_ = false;
  std::map<uint32_t, PendingCandidate> pending_;
  GateLedger ledger_;
  FloorPlanes planes_;
  uint64_t verdicts_reused_ = 0;
  uint32_t next_candidate_ = 1;
  uint32_t keyframe_id_ = 0;  // latest keyframe, 0 = none yet
  std::optional<Pose3> last_keyframe_pose_;

  Counters counters_;
  uint64_t ungated_fusions_ = 0;
  uint64_t tier0_recoveries_ = 0;
  std::array<uint64_t, 5> firings_{};
};

}  // namespace fsnav::reactive
