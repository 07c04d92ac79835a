// Floor change (paper §Event-Triggered Deliberation, "Floor changes"): one text call over
// the per-floor summaries, on the proxy's floor cap. The memory's summaries (rooms seen,
// confirmed objects) are joined with the base's view of each floor (explored area,
// frontiers); without the memory the base's figures alone are sent.
#include <fmt/format.h>

#include <map>

#include "loop_context.hpp"

namespace fsnav::delib {

namespace {

struct FloorText {
  const fsnav_msg_FloorInfo* base = nullptr;
  const fsnav_msg_FloorSummary* memory = nullptr;
};

std::string summary_text(int floor, const FloorText& f) {
  std::string text = fmt::format("floor {}:", floor);
  if (f.base) {
    text += fmt::format(" {:.0f} m² explored, {} frontiers left{};", f.base->explored_m2, f.base->frontier_count,
                        f.base->exhausted ? " (exhausted)" : "");
  }
  if (f.memory) {
    std::string rooms, objects;
    for (const auto& r : dds::items(f.memory->rooms_seen)) rooms += (rooms.empty() ? "" : ", ") + std::string(r);
    for (const auto& o : dds::items(f.memory->confirmed_objects)) {
      objects += fmt::format("{}{} x{}", objects.empty() ? "" : ", ", o.category, o.count);
    }
    text += " rooms seen: " + (rooms.empty() ? std::string("none identified") : rooms) + ";";
    text += " objects confirmed: " + (objects.empty() ? std::string("none") : objects) + ";";
  }
  return text;
}

}  // namespace

Decision run_floor_change(const LoopContext& loop) {
  const fsnav_msg_Trigger& t = loop.trigger;
  Decision decision;
  auto summaries = loop.query_memory(fsnav_msg_MEMORY_FLOOR_SUMMARY, -1, t.pose.x, t.pose.y, 0, 8);
  std::map<int, FloorText> floors;
  for (const auto& f : dds::items(t.floors)) floors[f.floor].base = &f;
  if (summaries && (*summaries)->status == fsnav_msg_STATUS_OK) {
    for (const auto& f : dds::items((*summaries)->floors)) floors[f.floor].memory = &f;
  }
  if (floors.size() < 2) {
    return fallback(decision, fsnav_msg_FALLBACK_EMPTY_MEMORY, fmt::format("{} floor(s) known: nothing to choose", floors.size()));
  }
  vlm::CompleteRequest request = loop.request();
  std::string listing;
  for (const auto& [floor, f] : floors) {
    const std::string text = summary_text(floor, f);
    listing += "- " + text + "\n";
    auto* c = request.mutable_context()->add_candidates();
    c->set_label(fmt::format("floor {}", floor));
    c->set_floor(floor);
    c->set_description(text);
  }
  auto values = loop.prompt_values();
  values["current_floor"] = std::to_string(t.floor);
  values["floors"] = listing;
  add_text(request, fill_prompt(loop.skill.prompt("summaries"), values));

  const slow::CallOutcome outcome = loop.call(request, decision);
  if (!outcome.ok()) return fallback(decision, outcome.cause, outcome.detail);
  if (!outcome.reply["change"].get<bool>()) {
    return fallback(decision, fsnav_msg_FALLBACK_DECLINED, "stay on this floor: " + outcome.reply.value("reason", ""));
  }
  const int target = outcome.reply.value("floor", t.floor);
  if (!floors.count(target) || target == t.floor) {
    return fallback(decision, fsnav_msg_FALLBACK_UNPARSABLE, fmt::format("change to floor {}, not a known other floor", target));
  }
  decision.kind = fsnav_msg_COMMAND_CHANGE_FLOOR;
  decision.target_floor = target;
  decision.rationale = fmt::format("to floor {}: {}", target, outcome.reply.value("reason", ""));
  return decision;
}

}  // namespace fsnav::delib
