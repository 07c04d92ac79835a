#include "fsnav/deliberator/deliberator.hpp"

#include <spdlog/spdlog.h>

#include "loop_context.hpp"

namespace fsnav::deliberator {

EpisodeSettings episode_settings(const fsnav_msg_EpisodeSpec& spec) {
  EpisodeSettings e;
  e.episode_id = spec.episode_id;
  e.run_key = slow::proxy_run_key(spec.run_id, spec.arm, spec.episode_id);
  e.goal = spec.goal_category;
  e.frontier_choice = spec.ablation.frontier_choice;
  e.evidence = spec.ablation.evidence;
  e.semantic_grid = spec.ablation.semantic_grid;
  e.rescan = spec.ablation.rescan;
  return e;
}

void to_message(const Decision& d, const std::string& episode_id, long step, fsnav_msg_Command& out) {
  dds::assign(out.episode_id, episode_id);
  out.step = static_cast<int32_t>(step);
  out.kind = d.kind;
  out.fallback = d.fallback;
  out.target_x = d.target_x;
  out.target_y = d.target_y;
  out.target_floor = d.target_floor;
  out.validity_steps = static_cast<int32_t>(d.validity_steps);
  out.heading_rad = d.heading_rad;
  dds::assign_sequence(out.macro, d.macro.data(), std::min<size_t>(d.macro.size(), 32));
  out.region_radius_m = d.region_radius_m;
  out.calls = d.tally.calls;
  out.image_calls = d.tally.image_calls;
  out.think_s = d.tally.think_s;
  dds::assign(out.rationale, d.rationale);
}

Deliberator::Deliberator(DeliberatorSettings settings, const SkillRegistry& skills, KnowledgeGraph graph,
                         slow::ModelPort& model, slow::MemoryPort& memory)
    : settings_(std::move(settings)), skills_(skills), graph_(std::move(graph)), model_(model), memory_(memory) {
  for (int c = fsnav_msg_FALLBACK_NONE; c <= fsnav_msg_FALLBACK_NO_DELIBERATOR; ++c) {
    fallbacks_[static_cast<fsnav_msg_FallbackCause>(c)] = 0;
  }
}

void Deliberator::start_episode(EpisodeSettings episode) {
  episode_ = std::move(episode);
  last_trigger_step_.clear();
  stall_.reset();
  rescans_per_floor_.clear();
}

Decision Deliberator::handle(const fsnav_msg_Trigger& trigger) {
  ++decisions_;
  const SkillSpec* skill = skills_.for_trigger(trigger.kind);
  Decision decision;
  if (!skill) {
    decision = fallback({}, fsnav_msg_FALLBACK_NO_SKILL, std::string("no skill handles ") + trigger_name(trigger.kind));
  } else if (auto last = last_trigger_step_.find(skill->name);
             last != last_trigger_step_.end() && trigger.step - last->second < settings_.retrigger_min_steps) {
    decision = fallback({}, fsnav_msg_FALLBACK_BUDGET,
                        fmt::format("{} re-triggered {} steps after the last one (minimum {})", skill->name,
                                    trigger.step - last->second, settings_.retrigger_min_steps));
  } else {
    last_trigger_step_[skill->name] = trigger.step;
    decision = dispatch(trigger, *skill);
  }
  ++fallbacks_[decision.fallback];
  const char* loop = skill ? skill->name.c_str() : trigger_name(trigger.kind);
  if (decision.fallback == fsnav_msg_FALLBACK_NONE) {
    spdlog::info("episode {} step {}: {} -> command {} after {} calls ({} with images, {:.1f} s): {}",
                 episode_.episode_id, trigger.step, loop, static_cast<int>(decision.kind), decision.tally.calls,
                 decision.tally.image_calls, decision.tally.think_s, decision.rationale);
  } else {
    spdlog::info("episode {} step {}: {} -> reactive base ({}) after {} calls: {}", episode_.episode_id,
                 trigger.step, loop, slow::to_string(decision.fallback), decision.tally.calls, decision.rationale);
  }
  return decision;
}

Decision Deliberator::dispatch(const fsnav_msg_Trigger& trigger, const SkillSpec& skill) {
  const auto deadline = std::chrono::steady_clock::now() +
                        std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(skill.budget.wall_clock_s));
  const LoopContext loop{settings_, skill, graph_, model_, memory_, episode_, trigger, deadline};
  if (skill.name == "recovery") return run_recovery(loop, stall_);
  if (skill.name == "distant_frontier") return run_distant_frontier(loop);
  if (skill.name == "rescan") {
    if (!episode_.rescan) return fallback({}, fsnav_msg_FALLBACK_NO_SKILL, "rescan is off in this episode's ablation");
    return run_rescan(loop, rescans_per_floor_[trigger.floor]);
  }
  return run_floor_change(loop);
}

}  // namespace fsnav::deliberator
