// Floor change (paper §Event-Triggered Deliberation, "Floors"; appendix: "floor stalled,
// multiple floors known", a single text call), on the proxy's floor cap. The candidates are
// the known floors other than the current one, visited or known only by a stair the robot saw
// or took (the base's trigger lists both), each reached by going up or down: "stair S1", "S2",
// ... in floor order. Each is described by what the memory holds of it (rooms seen, objects
// seen) and by the base's view of it (explored area, frontiers left: the explored fraction).
// The model chooses "stay", or "up"/"down" by a named stair. Only the floors the base's floor
// rule would take a stair toward now are offered (FloorInfo.open): a visited floor the base
// would not go back to from here is listed as known, not as a choice. A model that weighs the
// rooms seen had sent robots from the goal's floor back to floors already searched (docs/
// slow_layer.md, "The floor loop").
#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "loop_context.hpp"

namespace fsnav::deliberator {

namespace {

struct FloorText {
  const fsnav_msg_FloorInfo* base = nullptr;
  const fsnav_msg_FloorSummary* memory = nullptr;
};

// A floor the base lists with nothing explored and no frontier was never stood on: a stair
// that leads there is all it knows of it.
bool visited(const FloorText& f) {
  return !f.base || f.base->explored_m2 > 0 || f.base->frontier_count > 0 || f.base->exhausted;
}

std::string explored_text(const FloorText& f) {
  if (!visited(f)) return "not visited yet (known from a stair), explored fraction none;";
  if (!f.base) return "visited;";
  const char* fraction = f.base->exhausted ? "all" : f.base->frontier_count == 0 ? "most" : "part";
  return fmt::format("{:.0f} m² explored, {} frontiers left, explored fraction {};", f.base->explored_m2,
                     f.base->frontier_count, fraction);
}

std::string summary_text(int floor, const FloorText& f) {
  std::string text = fmt::format("floor {}: ", floor) + explored_text(f);
  std::string rooms, objects;
  if (f.memory) {
    for (const auto& r : dds::items(f.memory->rooms_seen)) rooms += (rooms.empty() ? "" : ", ") + std::string(r);
    for (const auto& o : dds::items(f.memory->confirmed_objects)) {
      objects += fmt::format("{}{} x{}", objects.empty() ? "" : ", ", o.category, o.count);
    }
  }
  text += " rooms seen: " + (rooms.empty() ? std::string("none identified") : rooms) + ";";
  text += " objects seen: " + (objects.empty() ? std::string("none") : objects) + ";";
  return text;
}

struct StairOption {
  std::string stair;  // "S1", ...
  std::string move;   // "up" or "down"
  int floor;
};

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
  const int here = static_cast<int>(t.floor);
  std::vector<StairOption> options;
  std::string not_offered;
  for (const auto& [floor, f] : floors) {
    if (floor == here) continue;
    if (f.base && f.base->open) {
      options.push_back({fmt::format("S{}", options.size() + 1), floor > here ? "up" : "down", floor});
    } else {
      not_offered += "- " + summary_text(floor, f) + "\n";
    }
  }
  if (options.empty()) {
    return fallback(decision, fsnav_msg_FALLBACK_EMPTY_MEMORY,
                    fmt::format("{} floor(s) known, none open from here: nothing to choose", floors.size()));
  }
  vlm::CompleteRequest request = loop.request();
  const std::string here_text = summary_text(here, floors[here]);
  request.mutable_context()->set_floor_description(here_text);
  std::string listing = "- stay on " + here_text + "\n";
  for (const StairOption& o : options) {
    const std::string text = summary_text(o.floor, floors[o.floor]);
    listing += fmt::format("- go {} by stair {} to {}\n", o.move, o.stair, text);
    auto* c = request.mutable_context()->add_candidates();
    c->set_label(o.stair);
    c->set_floor(o.floor);
    c->set_description(fmt::format("go {} to {}", o.move, text));
  }
  if (!not_offered.empty()) listing += "Also known, not a choice now:\n" + not_offered;
  auto values = loop.prompt_values();
  values["current_floor"] = std::to_string(here);
  values["floors"] = listing;
  add_text(request, fill_prompt(loop.skill.prompt("summaries"), values));

  const slow::CallOutcome outcome = loop.call(request, decision);
  if (!outcome.ok()) return fallback(decision, outcome.cause, outcome.detail);
  const std::string move = outcome.reply["move"].get<std::string>();
  if (move == "stay") {
    return fallback(decision, fsnav_msg_FALLBACK_DECLINED, "stay on this floor: " + outcome.reply.value("reason", ""));
  }
  const std::string stair = outcome.reply.value("stair", "");
  const auto chosen = std::find_if(options.begin(), options.end(), [&](const StairOption& o) { return o.stair == stair; });
  if (chosen == options.end() || chosen->move != move) {
    return fallback(decision, fsnav_msg_FALLBACK_UNPARSABLE, fmt::format("go {} by stair '{}': not a known stair {}", move, stair, move));
  }
  decision.kind = fsnav_msg_COMMAND_CHANGE_FLOOR;
  decision.target_floor = chosen->floor;
  decision.rationale = fmt::format("{} by stair {} to floor {}: {}", move, stair, chosen->floor, outcome.reply.value("reason", ""));
  return decision;
}

}  // namespace fsnav::deliberator
