// Contact-stall recovery, model tier (paper §Event-Triggered Deliberation, "Contact
// stalls"): one round per trigger. A repeat trigger in the same stall means the last
// escape did not free the robot: the next round lists every tried heading as a negative;
// after the skill's rounds the region is disabled.
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "loop_context.hpp"

namespace fsnav::deliberator {

namespace {

double wrap_pi(double a) { return std::remainder(a, 2 * std::numbers::pi); }
double degrees(double r) { return r * 180.0 / std::numbers::pi; }

bool same_stall(const StallState& stall, const fsnav_msg_Trigger& t, const RecoverySettings& s) {
  return t.step - stall.last_step <= s.same_stall_steps &&
         std::hypot(t.pose.x - stall.x, t.pose.y - stall.y) <= s.same_stall_radius_m;
}

// The trigger's negatives (the base's) and ours, in the world frame, without duplicates.
std::vector<double> negatives(const StallState& stall, const fsnav_msg_Trigger& t) {
  std::vector<double> out = stall.tried_headings_rad;
  for (float h : dds::items(t.tried_headings_rad)) {
    const bool known = std::any_of(out.begin(), out.end(), [&](double o) { return std::abs(wrap_pi(o - h)) < 1e-3; });
    if (!known) out.push_back(h);
  }
  return out;
}

std::string tried_text(const std::vector<double>& tried, double yaw) {
  if (tried.empty()) return "none yet";
  std::string out;
  for (double h : tried) out += fmt::format("{}{:.0f}°", out.empty() ? "" : ", ", degrees(wrap_pi(h - yaw)));
  return out;
}

std::vector<fsnav_msg_ActionKind> escape_macro(double relative_rad, const RecoverySettings& s) {
  std::vector<fsnav_msg_ActionKind> macro;
  const int turns = static_cast<int>(std::lround(std::abs(degrees(relative_rad)) / s.turn_deg));
  for (int i = 0; i < turns; ++i) macro.push_back(relative_rad > 0 ? fsnav_msg_ACTION_TURN_LEFT : fsnav_msg_ACTION_TURN_RIGHT);
  for (int i = 0; i < s.forward_steps; ++i) macro.push_back(fsnav_msg_ACTION_MOVE_FORWARD);
  return macro;
}

}  // namespace

Decision run_recovery(const LoopContext& loop, std::optional<StallState>& stall) {
  const fsnav_msg_Trigger& t = loop.trigger;
  const RecoverySettings& s = loop.settings.recovery;
  if (!stall || !same_stall(*stall, t, s)) stall = StallState{t.step, t.step, t.pose.x, t.pose.y, 0, {}};
  stall->last_step = t.step;
  Decision decision;
  if (stall->rounds >= loop.skill.budget.rounds) {
    decision.kind = fsnav_msg_COMMAND_DISABLE_REGION;
    decision.target_x = stall->x;
    decision.target_y = stall->y;
    decision.target_floor = t.floor;
    decision.region_radius_m = static_cast<float>(s.disable_radius_m);
    decision.rationale = fmt::format("{} escape rounds did not free the robot: region disabled", stall->rounds);
    stall.reset();
    return decision;
  }

  auto view = loop.query_memory(fsnav_msg_MEMORY_RECALL_VIEW, t.floor, t.pose.x, t.pose.y, t.keyframe_id, 1);
  if (!view) return fallback(decision, fsnav_msg_FALLBACK_EMPTY_MEMORY, "memory did not answer the view recall");
  if ((*view)->status != fsnav_msg_STATUS_OK || (*view)->jpeg._length == 0) {
    return fallback(decision, fsnav_msg_FALLBACK_EMPTY_MEMORY,
                    fmt::format("current view {} not recalled: {}", t.keyframe_id, (*view)->message));
  }
  const std::vector<double> tried = negatives(*stall, t);
  ++stall->rounds;

  vlm::CompleteRequest request = loop.request();
  auto values = loop.prompt_values();
  values["tried_headings"] = tried_text(tried, t.pose.yaw);
  values["round"] = std::to_string(stall->rounds);
  values["rounds"] = std::to_string(loop.skill.budget.rounds);
  add_image(request, jpeg_of(**view), "current view", t.floor, t.pose);
  add_text(request, fill_prompt(loop.skill.prompt("escape"), values));
  for (double h : tried) request.mutable_context()->add_tried_headings_rad(h);

  const slow::CallOutcome outcome = loop.call(request, decision);
  if (!outcome.ok()) return fallback(decision, outcome.cause, outcome.detail);
  const double relative = outcome.reply["heading_deg"].get<double>() * std::numbers::pi / 180.0;
  const double heading = wrap_pi(t.pose.yaw + relative);
  stall->tried_headings_rad = tried;
  stall->tried_headings_rad.push_back(heading);
  decision.kind = fsnav_msg_COMMAND_ESCAPE_MACRO;
  decision.heading_rad = static_cast<float>(heading);
  decision.macro = escape_macro(relative, s);
  decision.rationale = fmt::format("round {}: escape {:.0f}° ({})", stall->rounds, degrees(relative),
                                   outcome.reply.value("reason", ""));
  return decision;
}

}  // namespace fsnav::deliberator
