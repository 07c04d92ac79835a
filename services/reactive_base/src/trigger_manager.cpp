// TriggerManager: the detectors, tier 0 and escalation, and the answers to the step's triggers.
#include "fsnav/reactive_base/trigger_manager.hpp"

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "fsnav/reactive_base/floor_stall.hpp"
#include "fsnav/reactive_base/frontiers.hpp"

namespace fsnav::reactive_base {

TriggerManager::TriggerManager(const ReactiveConfig& config, const EpisodeContext& episode, const RobotState& robot,
                               SlowLayerCounters& counters, Parts parts)
    : config_(config),
      episode_(episode),
      robot_(robot),
      counters_(counters),
      parts_(parts),
      contact_(config.triggers),
      displacement_(config.triggers),
      retrigger_(config.triggers.min_retrigger_steps) {}

void TriggerManager::begin_step() {
  raised_.clear();
  answered_.clear();
  deliberated_ = false;
}

void TriggerManager::detect(const StepInput& input, PerceptionOutput& out) {
  detect_stalls(input, out);
  detect_exploration_triggers(out);
}

void TriggerManager::detect_stalls(const StepInput& input, PerceptionOutput& out) {
  const long step = robot_.step;
  const bool suspended = parts_.decision.macro_pending() || parts_.stairs.climbing();
  if (contact_.update(step, input.collisions, suspended)) on_stall(TriggerKind::ContactStall, out);
  const bool moving_forward = parts_.decision.last_action() == ActionKind::MoveForward;
  if (displacement_.update(step, robot_.position(), moving_forward, suspended)) {
    on_stall(TriggerKind::NoDisplacement, out);
  }
  // Tier 0 did not get the robot away within the displacement window: escalate.
  if (last_tier0_step_ && step - *last_tier0_step_ >= config_.triggers.displacement_window) {
    if ((robot_.position() - tier0_position_).norm() < config_.triggers.displacement_min_m) {
      escalate(tier0_kind_, out);
    } else {
      last_tier0_step_.reset();
    }
  }
}

void TriggerManager::detect_exploration_triggers(PerceptionOutput& out) {
  FloorState& f = parts_.maps.here();
  if (parts_.decision.macro_pending() || parts_.stairs.active() || f.scan_remaining > 0) return;
  if (parts_.decision.goal_known()) return;
  // A frontier the slow layer chose is pursued without a new frontier question, but the floor
  // is still judged: a chosen frontier on a floor without the goal otherwise held the robot
  // there past every stall window (docs/reactive_base.md, "When each floor rule fires").
  if (!parts_.decision.persistent_valid()) detect_frontier_triggers(f, out);
  detect_floor_stall(f, out);
}

void TriggerManager::detect_frontier_triggers(FloorState& f, PerceptionOutput& out) {
  const long step = robot_.step;
  if (!f.frontiers.empty()) {
    // A frontier choice: none followed yet, or the followed one was reached or has gone.
    const bool choosing = parts_.decision.followed_frontier() == nullptr;
    double nearest = INFINITY;
    for (const Frontier& fr : f.frontiers) nearest = std::min(nearest, fr.distance_m);
    const bool ask = (episode_.frontier_choice == FrontierChoice::DeliberateAll) ||
                     (episode_.frontier_choice == FrontierChoice::DeliberateFar &&
                      distant_frontier(nearest, config_.triggers.far_distance_m));
    if (choosing && ask && retrigger_.allowed(TriggerKind::DistantFrontier, step)) {
      count_firing(TriggerKind::DistantFrontier);
      emit(TriggerKind::DistantFrontier, out);
    }
  } else if (episode_.rescan && f.rescans < config_.triggers.rescans_per_floor &&
             retrigger_.allowed(TriggerKind::FrontierExhaustion, step)) {
    count_firing(TriggerKind::FrontierExhaustion);
    ++f.rescans;
    ++counters_.rescans_fired;
    emit(TriggerKind::FrontierExhaustion, out);
  }
}

void TriggerManager::detect_floor_stall(FloorState& f, PerceptionOutput& out) {
  // Known floors walk every floor's stair landmarks (an axis fit per seen stair): once a step.
  const std::set<int> known = parts_.maps.known_floors();
  const FloorStallCause stall = floor_stall_cause(f, config_.triggers, parts_.maps.unvisited_among(known));
  if (stall == FloorStallCause::None || known.size() < 2 || !retrigger_.allowed(TriggerKind::FloorStall, robot_.step)) {
    return;
  }
  count_firing(TriggerKind::FloorStall);
  f.last_stall = stall;
  ++f.stalls_here;
  f.explored_history.clear();  // a floor the robot stays on is judged again over a fresh window
  spdlog::info("step {}: floor {} stalls ({})", robot_.step, parts_.maps.index(), to_string(stall));
  emit(TriggerKind::FloorStall, out);
}

void TriggerManager::on_stall(TriggerKind kind, PerceptionOutput& out) {
  count_firing(kind);
  const long step = robot_.step;
  const bool recent_tier0 = last_tier0_step_ && step - *last_tier0_step_ <= config_.behaviour.escalation_window;
  if (recent_tier0) {
    escalate(kind, out);
    return;
  }
  // Tier 0: suppress the pursued target and replan; no model call.
  last_tier0_step_ = step;
  tier0_position_ = robot_.position();
  tier0_kind_ = kind;
  ++tier0_recoveries_;
  parts_.decision.forget_tried_headings();
  parts_.decision.give_up_target();
  spdlog::info("step {}: {} -> tier 0 (target suppressed, replanning)", step, to_string(kind));
}

// Past tier 0: the slow layer is asked (when present); the base's own recovery otherwise.
void TriggerManager::escalate(TriggerKind kind, PerceptionOutput& out) {
  last_tier0_step_.reset();
  parts_.decision.note_tried_heading(robot_.pose.yaw);
  if (retrigger_.allowed(kind, robot_.step)) {
    emit(kind, out);
  } else {
    parts_.decision.queue_base_recovery();
  }
}

void TriggerManager::emit(TriggerKind kind, PerceptionOutput& out) {
  const long step = robot_.step;
  const int floor = parts_.maps.index();
  retrigger_.record(kind, step);
  raised_.push_back(kind);
  ++counters_.triggers;
  TriggerEvent e;
  e.kind = kind;
  e.step = step;
  e.pose = robot_.pose;
  e.floor = floor;
  e.frontiers = parts_.maps.frontier_summaries();
  e.floors = parts_.maps.floor_summaries();
  const std::set<int> open = parts_.stairs.open_floors();
  for (FloorSummary& f : e.floors) f.open = open.count(f.floor) > 0;
  e.tried_headings_rad = parts_.decision.tried_headings();
  e.keyframe_id = parts_.memory.keyframe_id();
  TriggerOutcome outcome;
  outcome.kind = kind;
  outcome.step = step;
  outcome.floor = floor;
  outcome.pose = robot_.pose;
  describe_base_choice(outcome);
  spdlog::info("step {}: trigger {} ({} frontiers, floor {}; the base's own answer: {})", step, to_string(kind),
               e.frontiers.size(), floor, outcome.base_choice);
  audit_.add(std::move(outcome));
  out.triggers.push_back(std::move(e));
}

void TriggerManager::describe_base_choice(TriggerOutcome& outcome) const {
  switch (outcome.kind) {
    case TriggerKind::DistantFrontier: {
      const auto& frontiers = parts_.maps.here().frontiers;
      const auto best = best_frontier(frontiers, config_.frontiers);
      outcome.base_choice = best == frontiers.end() ? "no target" : fmt::format("frontier {}", best->id);
      if (best != frontiers.end()) outcome.base_value = best->value;
      return;
    }
    case TriggerKind::FrontierExhaustion: outcome.base_choice = "no target"; return;
    case TriggerKind::ContactStall:
    case TriggerKind::NoDisplacement:
      outcome.base_choice = heading_words(parts_.decision.base_recovery_heading(), robot_.pose.yaw);
      return;
    case TriggerKind::FloorStall: {
      const auto floor = parts_.stairs.base_floor_choice();
      outcome.base_choice = floor ? fmt::format("floor {}", *floor) : "stay";
      return;
    }
  }
}

bool TriggerManager::take_command(TriggerKind answered, const DeliberatorCommand& command) {
  // The floor decision has its own cap at the proxy: its calls are counted apart.
  if (answered == TriggerKind::FloorStall) {
    counters_.floor_calls += command.calls;
  } else {
    counters_.calls += command.calls;
    counters_.image_calls += command.image_calls;
  }
  counters_.think_s += command.think_s;
  TriggerOutcome* outcome = audit_.unresolved(robot_.step, answered);
  if (outcome) {
    outcome->calls = command.calls;
    outcome->image_calls = command.image_calls;
    outcome->think_s = command.think_s;
  }
  if (command.fallback != FallbackCause::None || command.kind == CommandKind::None) {
    note_fallback(command.fallback);
    return false;
  }
  if (outcome) {
    outcome->resolution = TriggerResolution::Command;
    describe_command(*outcome, command, parts_.maps.here().frontiers, robot_.pose.yaw);
  }
  answered_.push_back(answered);
  return true;
}

void TriggerManager::note_fallback(FallbackCause cause) {
  // A command that commands nothing without saying why is the loop declining.
  const FallbackCause counted = cause == FallbackCause::None ? FallbackCause::Declined : cause;
  ++counters_.fallbacks;
  ++counters_.fallback_causes[static_cast<size_t>(counted)];
  if (TriggerOutcome* outcome = audit_.unresolved(robot_.step, std::nullopt)) {
    outcome->resolution = TriggerResolution::Fallback;
    outcome->fallback = counted;
  }
}

void TriggerManager::apply_unanswered() {
  for (TriggerKind kind : raised_) {
    if (std::find(answered_.begin(), answered_.end(), kind) != answered_.end()) continue;
    if (kind == TriggerKind::ContactStall || kind == TriggerKind::NoDisplacement) parts_.decision.queue_base_recovery();
    // Nobody decided the floor question: the base's own answer is to take known stairs to a
    // floor it has not been on, or back to one left for lack of a cue (otherwise a floor whose
    // frontiers never run out, e.g. ones it cannot reach, holds it for the whole episode).
    if (kind == TriggerKind::FloorStall) {
      if (const auto destination = parts_.stairs.base_floor_choice()) parts_.stairs.start(*destination);
    }
  }
  answered_ = raised_;  // handled once
}

}  // namespace fsnav::reactive_base
