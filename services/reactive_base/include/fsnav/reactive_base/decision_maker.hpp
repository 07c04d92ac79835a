#pragma once
// The decision of a step: the arbiter's priority (recovery macro > stairs > goal > second look
// > persistent target > scan > frontier) and the motion of the source in authority, toward the
// goal, an instance due a second look (the gate ledger's), the deliberator's target or the best
// frontier. It keeps what the robot pursues between steps (the
// followed frontier, the persistent target, the recovery macro and the headings it tried), and
// turns a deliberator's command into that.
#include <Eigen/Core>

#include <deque>
#include <optional>
#include <vector>

#include "fsnav/reactive_base/arbiter.hpp"
#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/floor_maps.hpp"
#include "fsnav/reactive_base/gate_ledger.hpp"
#include "fsnav/reactive_base/path_follower.hpp"
#include "fsnav/reactive_base/robot_state.hpp"
#include "fsnav/reactive_base/stair_controller.hpp"
#include "fsnav/reactive_base/target_suppression.hpp"
#include "fsnav/reactive_base/types.hpp"

namespace fsnav::reactive_base {

class DecisionMaker {
 public:
  struct Choice {
    ActionKind action = ActionKind::TurnLeft;
    ControlMode mode = ControlMode::Stopped;
    StopReason reason = StopReason::None;
    Eigen::Vector2d target = Eigen::Vector2d::Zero();

    bool take(std::optional<ActionKind> a, ControlMode source_mode);
  };

  DecisionMaker(const ReactiveConfig& config, const RobotState& robot, FloorMaps& maps, StairController& stairs,
                PathFollower& path, TargetSuppression& suppression, GateLedger& ledger)
      : config_(config),
        robot_(robot),
        maps_(maps),
        stairs_(stairs),
        path_(path),
        suppression_(suppression),
        ledger_(ledger) {}

  // This step's action; remembered as the last action.
  Choice choose();
  // The deliberator's command (not a fallback) becomes what the robot pursues. A target that
  // answers a frontier choice (`chosen_frontier`) is that frontier: it is pursued while the
  // floor still has a frontier there.
  void follow(const DeliberatorCommand& command, bool chosen_frontier = false);
  // Tier 0 of a stall: the pursued frontier is suppressed for a while and the path replanned.
  void give_up_target();
  // The base's own recovery: toward the most open heading not tried in this stall.
  void queue_base_recovery();
  // The heading (world frame) the base's own recovery would take now: the longest clear run
  // in its map among the directions not tried in this stall.
  double base_recovery_heading() const;
  // A new stall starts with no heading tried; an escalation counts the one the robot faces.
  void forget_tried_headings() { tried_headings_.clear(); }
  void note_tried_heading(double heading) { tried_headings_.push_back(static_cast<float>(heading)); }
  const std::vector<float>& tried_headings() const { return tried_headings_; }
  // On another floor nothing pursued on the last one is valid.
  void on_floor_changed();
  // A path through a cell that just became obstacle is stale.
  void replan() { path_.reset(); }

  ActionKind last_action() const { return last_action_; }
  bool macro_pending() const { return !macro_.empty(); }
  // A confirmed goal instance on this floor that was not found unreachable.
  bool goal_known() const;
  bool persistent_valid() const;
  // The frontier the base follows, while it exists and is not reached.
  const Frontier* followed_frontier() const;

 private:
  void act(Authority authority, Choice& choice);
  // Nothing to explore on this floor: lift suppressions, else another floor, else STOP.
  void act_on_nothing(Choice& choice);
  std::optional<ActionKind> act_goal(Eigen::Vector2d& target, StopReason& reason);
  std::optional<ActionKind> act_persistent(Eigen::Vector2d& target);
  // The second look pursued, kept while its instance is due one; else the nearest one due.
  bool second_look_near();
  std::optional<ActionKind> act_second_look(Eigen::Vector2d& target);
  std::nullopt_t give_up_second_look(const char* why);
  std::optional<ActionKind> act_frontier(Eigen::Vector2d& target);
  std::optional<ActionKind> go_to(const Eigen::Vector2d& goal, double radius_m, double goal_tolerance_m = 0.1);
  void queue_escape(const DeliberatorCommand& command);
  bool in_view(const ObjectInstance& instance) const;

  struct PersistentTarget {
    Eigen::Vector2d position;
    int floor;
    long until_step;
    bool chosen_frontier = false;  // done once no frontier of the floor is left there
  };
  // A frontier of this floor within the frontiers' match radius of `position`: the same frontier.
  bool frontier_at(const Eigen::Vector2d& position) const;

  struct PursuedLook {
    SecondLook look;
    long started_step;
    int facing_steps = 0;  // steps it was in view, near enough, and not detected
  };

  const ReactiveConfig& config_;
  const RobotState& robot_;
  FloorMaps& maps_;
  StairController& stairs_;
  PathFollower& path_;
  TargetSuppression& suppression_;
  GateLedger& ledger_;

  std::deque<ActionKind> macro_;
  std::optional<Frontier> frontier_target_;
  std::optional<PersistentTarget> persistent_;
  std::optional<PursuedLook> second_look_;
  ActionKind last_action_ = ActionKind::TurnLeft;
  std::vector<float> tried_headings_;
  bool goal_unreachable_ = false;
};

}  // namespace fsnav::reactive_base
