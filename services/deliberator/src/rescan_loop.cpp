// Rescan on frontier exhaustion (paper §Event-Triggered Deliberation, "Frontier
// exhaustion"): one montage call over <= 8 remembered keyframes of this floor. A view with
// an overlooked passage becomes a persistent goal at that keyframe's pose; the base
// re-enables the targets it suppressed near it. Capped per floor.
#include <fmt/format.h>

#include "loop_context.hpp"

namespace fsnav::deliberator {

namespace {

std::string views_text(const fsnav_msg_MemoryReply& montage) {
  std::string out;
  for (uint32_t i = 0; i < montage.keyframes._length; ++i) {
    const auto& k = montage.keyframes._buffer[i];
    out += fmt::format("- view {}: seen at step {}{}\n", i + 1, k.step,
                       k.room_type[0] ? fmt::format(", in a room that looked like a {}", k.room_type) : "");
  }
  return out;
}

}  // namespace

Decision run_rescan(const LoopContext& loop, int& rescans_on_floor) {
  const fsnav_msg_Trigger& t = loop.trigger;
  Decision decision;
  if (rescans_on_floor >= loop.settings.rescan.per_floor) {
    return fallback(decision, fsnav_msg_FALLBACK_BUDGET,
                    fmt::format("{} rescans already on floor {}", rescans_on_floor, t.floor));
  }
  auto montage = loop.query_memory(fsnav_msg_MEMORY_MONTAGE, t.floor, t.pose.x, t.pose.y, 0,
                                   loop.settings.rescan.montage_tiles);
  if (!montage) return fallback(decision, fsnav_msg_FALLBACK_EMPTY_MEMORY, "memory did not answer the montage");
  const fsnav_msg_MemoryReply& m = **montage;
  if (m.status != fsnav_msg_STATUS_OK || m.jpeg._length == 0 || m.keyframes._length == 0) {
    return fallback(decision, fsnav_msg_FALLBACK_EMPTY_MEMORY, fmt::format("no montage of floor {}: {}", t.floor, m.message));
  }
  ++rescans_on_floor;

  vlm::CompleteRequest request = loop.request();
  // The montage is one image; the tiles' poses go in the TaskContext ("view N") so that a
  // ground-truth backend can tell what each tile shows.
  add_image(request, jpeg_of(m), fmt::format("montage of views 1-{}", m.keyframes._length), t.floor,
            m.keyframes._buffer[0].pose);
  for (uint32_t i = 0; i < m.keyframes._length; ++i) {
    const auto& k = m.keyframes._buffer[i];
    auto* c = request.mutable_context()->add_candidates();
    c->set_label(fmt::format("view {}", i + 1));
    c->set_x(k.pose.x);
    c->set_y(k.pose.y);
    c->set_yaw(k.pose.yaw);
    c->set_floor(static_cast<int32_t>(t.floor));
    c->set_description(k.room_type);
  }
  auto values = loop.prompt_values();
  values["floor"] = std::to_string(t.floor);
  values["views"] = views_text(m);
  add_text(request, fill_prompt(loop.skill.prompt("montage"), values));

  const slow::CallOutcome outcome = loop.call(request, decision);
  if (!outcome.ok()) return fallback(decision, outcome.cause, outcome.detail);
  if (!outcome.reply["found"].get<bool>()) {
    return fallback(decision, fsnav_msg_FALLBACK_DECLINED, "no overlooked passage: " + outcome.reply.value("reason", ""));
  }
  const int view = outcome.reply.value("view", 0);
  if (view < 1 || view > static_cast<int>(m.keyframes._length)) {
    return fallback(decision, fsnav_msg_FALLBACK_UNPARSABLE,
                    fmt::format("found a passage in view {}, but the montage has views 1-{}", view, m.keyframes._length));
  }
  const auto& k = m.keyframes._buffer[view - 1];
  decision.kind = fsnav_msg_COMMAND_PERSISTENT_TARGET;
  decision.target_x = k.pose.x;
  decision.target_y = k.pose.y;
  decision.target_floor = t.floor;
  decision.validity_steps = loop.settings.rescan.validity_steps;
  decision.rationale = fmt::format("view {} (keyframe {}): {}", view, k.keyframe_id, outcome.reply.value("reason", ""));
  return decision;
}

}  // namespace fsnav::deliberator
