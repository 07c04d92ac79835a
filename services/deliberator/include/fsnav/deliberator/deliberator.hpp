#pragma once
// The slow layer's runtime: one entry point for every trigger, dispatched to the skill
// that lists it, each loop bounded by its skill's budget. Every failure ends in a
// COMMAND_NONE with its FallbackCause: the reactive base is the single terminal state.
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "fsnav.h"
#include "fsnav/deliberator/knowledge_graph.hpp"
#include "fsnav/deliberator/settings.hpp"
#include "fsnav/deliberator/skill_registry.hpp"
#include "fsnav/slow/model_call.hpp"
#include "fsnav/slow/ports.hpp"

namespace fsnav::deliberator {

struct EpisodeSettings {
  std::string episode_id;
  std::string run_key;  // slow::proxy_run_key(run_id, arm, episode_id)
  std::string goal;
  fsnav_msg_FrontierChoice frontier_choice = fsnav_msg_FRONTIER_DELIBERATE_FAR;
  fsnav_msg_EvidenceMode evidence = fsnav_msg_EVIDENCE_ADAPTIVE;
  bool semantic_grid = true;
  bool rescan = true;
};
EpisodeSettings episode_settings(const fsnav_msg_EpisodeSpec& spec);

// What the loop decided, before it becomes a fsnav_msg_Command.
struct Decision {
  fsnav_msg_CommandKind kind = fsnav_msg_COMMAND_NONE;
  fsnav_msg_FallbackCause fallback = fsnav_msg_FALLBACK_NONE;
  double target_x = 0;
  double target_y = 0;
  int target_floor = 0;
  long validity_steps = 0;
  float heading_rad = 0;  // world frame
  std::vector<fsnav_msg_ActionKind> macro;
  float region_radius_m = 0;
  slow::DecisionTally tally;
  std::string rationale;
};
// Fills everything but request_id and requester (the Replier addresses it).
void to_message(const Decision& decision, const std::string& episode_id, long step, fsnav_msg_Command& out);

// The per-stall memory of the recovery loop: rounds spent and headings tried.
struct StallState {
  long first_step = 0;
  long last_step = 0;
  double x = 0;
  double y = 0;
  int rounds = 0;
  std::vector<double> tried_headings_rad;  // world frame
};

class Deliberator {
 public:
  Deliberator(DeliberatorSettings settings, const SkillRegistry& skills, KnowledgeGraph graph,
              slow::ModelPort& model, slow::MemoryPort& memory);

  // Resets every per-episode state (stalls, rescans per floor, re-trigger spacing).
  void start_episode(EpisodeSettings episode);
  const EpisodeSettings& episode() const { return episode_; }

  Decision handle(const fsnav_msg_Trigger& trigger);

  uint64_t decisions() const { return decisions_; }
  uint64_t fallbacks(fsnav_msg_FallbackCause cause) const { return fallbacks_.at(cause); }

 private:
  Decision dispatch(const fsnav_msg_Trigger& trigger, const SkillSpec& skill);

  DeliberatorSettings settings_;
  const SkillRegistry& skills_;
  KnowledgeGraph graph_;
  slow::ModelPort& model_;
  slow::MemoryPort& memory_;
  EpisodeSettings episode_;
  std::map<std::string, long> last_trigger_step_;  // per loop
  std::optional<StallState> stall_;
  std::map<int, int> rescans_per_floor_;
  uint64_t decisions_ = 0;
  std::map<fsnav_msg_FallbackCause, uint64_t> fallbacks_;
};

}  // namespace fsnav::deliberator
