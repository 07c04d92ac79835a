// Distant frontier (paper §Event-Triggered Deliberation, "Distant frontiers"): visual
// evidence only when text is insufficient. Round 1 is text only, built from memory
// retrieval per candidate and the goal's room affinities; the model commits or names at
// most images_per_call candidates; the next round carries their recalled keyframes. The
// one_shot ablation sends every candidate's view in one call instead.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "loop_context.hpp"

namespace fsnav::deliberator {

namespace {

struct Candidate {
  std::string label;  // "A", "B", ...
  fsnav_msg_FrontierInfo frontier;
  std::string description;
  std::optional<fsnav_msg_KeyframeRef> best_view;  // the top-ranked keyframe of its retrieval
  std::string retrieval_note;                      // the memory's word on that retrieval (its rung, or why none)
};

std::string bearing_text(const fsnav_msg_Trigger& t, double x, double y) {
  const double bearing = std::remainder(std::atan2(y - t.pose.y, x - t.pose.x) - t.pose.yaw, 2 * std::numbers::pi);
  const double deg = bearing * 180.0 / std::numbers::pi;
  if (std::abs(deg) < 15) return "ahead";
  if (std::abs(deg) > 165) return "behind";
  return fmt::format("{:.0f}° {}", std::abs(deg), deg > 0 ? "left" : "right");
}

// What the memory says about the area around a frontier, in words a model can weigh.
// The goal's name is never written here unless the memory saw one: the text must differ
// between candidates only in what is actually known about them.
std::string memory_text(const LoopContext& loop, const fsnav_msg_MemoryReply& r) {
  if (r.status == fsnav_msg_STATUS_DISABLED) return "no semantic memory available";
  if (r.status != fsnav_msg_STATUS_OK) return "nothing recorded around it yet";
  std::string text;
  if (r.room_estimate[0] != '\0') {
    text = fmt::format("likely {} (confidence {:.2f}; room prior {:.2f})", r.room_estimate, r.room_confidence,
                       loop.graph.affinity(loop.episode.goal, r.room_estimate));
  } else {
    text = "room type unknown";
  }
  std::vector<std::string> objects;
  for (const auto& instance : dds::items(r.instances)) {
    const std::string name = instance.category;
    if (std::find(objects.begin(), objects.end(), name) == objects.end() &&
        static_cast<int>(objects.size()) < loop.settings.frontier.objects_per_candidate) {
      objects.push_back(name);
    }
  }
  std::string listed;
  for (const auto& o : objects) listed += (listed.empty() ? "" : ", ") + o;
  text += objects.empty() ? "; no objects confirmed nearby" : "; objects seen nearby: " + listed;
  return text + fmt::format("; {:.0f}% of the area around it observed", 100.0 * r.coverage);
}

// Nearest frontiers first, up to max_candidates, each described from memory. Nullopt when
// the memory answered none of the retrievals.
std::optional<std::vector<Candidate>> gather_candidates(const LoopContext& loop) {
  std::vector<fsnav_msg_FrontierInfo> frontiers(dds::items(loop.trigger.frontiers).begin(),
                                                dds::items(loop.trigger.frontiers).end());
  std::stable_sort(frontiers.begin(), frontiers.end(),
                   [](const auto& a, const auto& b) { return a.distance_m < b.distance_m; });
  frontiers.resize(std::min<size_t>(frontiers.size(), static_cast<size_t>(loop.settings.frontier.max_candidates)));
  std::vector<Candidate> out;
  bool memory_answered = false;
  for (size_t i = 0; i < frontiers.size(); ++i) {
    const auto& f = frontiers[i];
    Candidate c{std::string(1, static_cast<char>('A' + i)), f, "", std::nullopt};
    auto reply = loop.query_memory(fsnav_msg_MEMORY_RETRIEVE, loop.trigger.floor, f.x, f.y, f.discovery_keyframe_id,
                                   loop.settings.frontier.retrieve_items);
    std::string memory = "memory did not answer";
    if (reply) {
      memory_answered = true;
      memory = memory_text(loop, **reply);
      if ((*reply)->keyframes._length > 0) c.best_view = (*reply)->keyframes._buffer[0];
      c.retrieval_note = (*reply)->message;
    }
    c.description = fmt::format("{:.1f} m away, {}; {}", f.distance_m, bearing_text(loop.trigger, f.x, f.y), memory);
    out.push_back(std::move(c));
  }
  if (!memory_answered) return std::nullopt;
  return out;
}

std::string candidates_text(const std::vector<Candidate>& candidates) {
  std::string out;
  for (const auto& c : candidates) out += "- " + c.label + ": " + c.description + "\n";
  return out;
}

vlm::CompleteRequest base_request(const LoopContext& loop, const std::vector<Candidate>& candidates) {
  vlm::CompleteRequest request = loop.request();
  for (const auto& c : candidates) {
    auto* ctx = request.mutable_context()->add_candidates();
    ctx->set_label(c.label);
    ctx->set_x(c.frontier.x);
    ctx->set_y(c.frontier.y);
    ctx->set_floor(static_cast<int32_t>(loop.trigger.floor));
    ctx->set_description(c.description);
  }
  return request;
}

const Candidate* find_label(const std::vector<Candidate>& candidates, const std::string& label) {
  for (const auto& c : candidates) {
    if (c.label == label) return &c;
  }
  return nullptr;
}

struct AttachedViews {
  std::vector<std::string> shown;  // the labels whose view went into the request
  std::string missing;             // per label not shown, why (for the fallback's detail)
};

// Recalls the best view of each candidate into the request.
AttachedViews attach_views(const LoopContext& loop, vlm::CompleteRequest& request,
                           const std::vector<const Candidate*>& wanted) {
  AttachedViews out;
  auto miss = [&](const Candidate& c, const std::string& why) {
    out.missing += (out.missing.empty() ? "" : "; ") + c.label + ": " + why;
  };
  for (const Candidate* c : wanted) {
    if (!c->best_view) {
      miss(*c, "no keyframe retrieved (" + c->retrieval_note + ")");
      continue;
    }
    auto view = loop.query_memory(fsnav_msg_MEMORY_RECALL_VIEW, loop.trigger.floor, c->frontier.x, c->frontier.y,
                                  c->best_view->keyframe_id, 1);
    if (!view) {
      miss(*c, "the memory did not answer the recall");
    } else if ((*view)->status != fsnav_msg_STATUS_OK || (*view)->jpeg._length == 0) {
      miss(*c, fmt::format("keyframe {} recalled without an image ({})", c->best_view->keyframe_id, (*view)->message));
    } else {
      add_image(request, jpeg_of(**view), "candidate " + c->label, loop.trigger.floor, c->best_view->pose);
      out.shown.push_back(c->label);
    }
  }
  return out;
}

std::string joined(const std::vector<std::string>& labels) {
  std::string out;
  for (const auto& l : labels) out += (out.empty() ? "" : ", ") + l;
  return out;
}

Decision commit(Decision decision, const LoopContext& loop, const Candidate& c, const std::string& reason) {
  decision.kind = fsnav_msg_COMMAND_PERSISTENT_TARGET;
  decision.target_x = c.frontier.x;
  decision.target_y = c.frontier.y;
  decision.target_floor = loop.trigger.floor;
  decision.validity_steps = loop.settings.frontier.validity_steps;
  decision.rationale = "frontier " + c.label + ": " + reason;
  return decision;
}

// A committing reply to a known label, or the fallback it deserves.
Decision read_commit(Decision decision, const LoopContext& loop, const std::vector<Candidate>& candidates,
                     const nlohmann::json& reply) {
  const std::string choice = reply.value("choice", "");
  const Candidate* chosen = find_label(candidates, choice);
  if (!chosen) {
    return fallback(decision, fsnav_msg_FALLBACK_UNPARSABLE, "commit names no offered candidate: '" + choice + "'");
  }
  return commit(decision, loop, *chosen, reply.value("reason", ""));
}

// The model saw nothing that favours a candidate: the base keeps the frontier it chose. A guess
// among cue-less frontiers sent robots across the floor past the near ones the base would
// finish first (docs/slow_layer.md, "No preference").
Decision keep_base_choice(Decision decision, const nlohmann::json& reply) {
  return fallback(decision, fsnav_msg_FALLBACK_DECLINED, "no preference: " + reply.value("reason", std::string()));
}

Decision one_shot(const LoopContext& loop, const std::vector<Candidate>& candidates, Decision decision) {
  vlm::CompleteRequest request = base_request(loop, candidates);
  std::vector<const Candidate*> all;
  for (const auto& c : candidates) {
    if (static_cast<int>(all.size()) < loop.settings.frontier.one_shot_max_images) all.push_back(&c);
  }
  const AttachedViews views = attach_views(loop, request, all);
  if (views.shown.empty()) {
    return fallback(decision, fsnav_msg_FALLBACK_EMPTY_MEMORY, "no candidate has a recalled view: " + views.missing);
  }
  auto values = loop.prompt_values();
  values["candidates"] = candidates_text(candidates);
  add_text(request, fill_prompt(loop.skill.prompt("one_shot"), values));
  const slow::CallOutcome outcome = loop.call(request, decision);
  if (!outcome.ok()) return fallback(decision, outcome.cause, outcome.detail);
  if (outcome.reply["decision"] == "no_preference") return keep_base_choice(decision, outcome.reply);
  if (outcome.reply["decision"] != "commit") {
    return fallback(decision, fsnav_msg_FALLBACK_DECLINED, "one-shot reply did not commit");
  }
  return read_commit(decision, loop, candidates, outcome.reply);
}

// A commitment from the text round alone is looked at before it is followed: the views of the
// chosen candidate and of the nearest others, up to the per-call cap. The descriptions carry the
// memory's room estimates and objects, the cues the base's value map already ranks frontiers
// by; a far commitment on them alone sent robots across floors without the goal as often as
// toward it (docs/slow_layer.md, "A text commitment is looked at"). Empty: follow it as it is
// (the setting is off, no round is left, or the chosen candidate has no view to look at).
std::vector<std::string> views_to_check(const LoopContext& loop, const std::vector<Candidate>& candidates,
                                        const nlohmann::json& reply, int round) {
  if (!loop.settings.frontier.text_commit_needs_view || round >= loop.skill.budget.rounds) return {};
  const Candidate* chosen = find_label(candidates, reply.value("choice", ""));
  if (!chosen || !chosen->best_view) return {};
  std::vector<std::string> labels{chosen->label};
  for (const auto& c : candidates) {
    if (static_cast<int>(labels.size()) >= loop.skill.budget.images_per_call) break;
    if (c.best_view && c.label != chosen->label) labels.push_back(c.label);
  }
  return labels;
}

}  // namespace

Decision run_distant_frontier(const LoopContext& loop) {
  Decision decision;
  if (loop.trigger.frontiers._length == 0) {
    return fallback(decision, fsnav_msg_FALLBACK_DECLINED, "the trigger lists no frontier");
  }
  auto candidates = gather_candidates(loop);
  if (!candidates) return fallback(decision, fsnav_msg_FALLBACK_EMPTY_MEMORY, "memory answered no retrieval");
  if (loop.episode.evidence == fsnav_msg_EVIDENCE_ONE_SHOT) return one_shot(loop, *candidates, decision);

  auto values = loop.prompt_values();
  values["candidates"] = candidates_text(*candidates);
  values["max_images"] = std::to_string(loop.skill.budget.images_per_call);
  std::vector<std::string> requested;  // empty: the text round
  std::optional<nlohmann::json> text_commit;  // a text-round commitment whose views are being looked at
  for (int round = 1; round <= loop.skill.budget.rounds; ++round) {
    vlm::CompleteRequest request = base_request(loop, *candidates);
    if (!requested.empty()) {
      std::vector<const Candidate*> wanted;
      for (const auto& label : requested) wanted.push_back(find_label(*candidates, label));
      const AttachedViews views = attach_views(loop, request, wanted);
      if (views.shown.empty()) {
        if (text_commit) return read_commit(decision, loop, *candidates, *text_commit);  // nothing to look at
        return fallback(decision, fsnav_msg_FALLBACK_EMPTY_MEMORY,
                        "no view recalled for " + joined(requested) + ": " + views.missing);
      }
      values["requested"] = joined(views.shown);
    }
    add_text(request, fill_prompt(loop.skill.prompt(requested.empty() ? "text_round" : "image_round"), values));
    const slow::CallOutcome outcome = loop.call(request, decision);
    if (!outcome.ok()) return fallback(decision, outcome.cause, outcome.detail);
    if (outcome.reply["decision"] == "commit") {
      if (requested.empty()) {
        requested = views_to_check(loop, *candidates, outcome.reply, round);
        if (!requested.empty()) {
          text_commit = outcome.reply;
          continue;
        }
      }
      return read_commit(decision, loop, *candidates, outcome.reply);
    }
    if (outcome.reply["decision"] == "no_preference") return keep_base_choice(decision, outcome.reply);

    requested.clear();
    for (const auto& label : outcome.reply.value("candidates", nlohmann::json::array())) {
      const std::string name = label.get<std::string>();
      if (find_label(*candidates, name) && static_cast<int>(requested.size()) < loop.skill.budget.images_per_call &&
          std::find(requested.begin(), requested.end(), name) == requested.end()) {
        requested.push_back(name);
      }
    }
    if (requested.empty()) {
      return fallback(decision, fsnav_msg_FALLBACK_UNPARSABLE, "image request names no offered candidate");
    }
  }
  return fallback(decision, fsnav_msg_FALLBACK_DECLINED,
                  fmt::format("no commitment within {} rounds", loop.skill.budget.rounds));
}

}  // namespace fsnav::deliberator
