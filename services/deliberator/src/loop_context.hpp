#pragma once
// What every loop shares: the trigger, the skill, the ports, the decision's deadline, and
// helpers for the request skeleton, memory queries and the decision's tally.
#include <chrono>
#include <optional>
#include <string>

#include "fsnav/deliberator/deliberator.hpp"

namespace fsnav::deliberator {

struct LoopContext {
  const DeliberatorSettings& settings;
  const SkillSpec& skill;
  const KnowledgeGraph& graph;
  slow::ModelPort& model;
  slow::MemoryPort& memory;
  const EpisodeSettings& episode;
  const fsnav_msg_Trigger& trigger;
  slow::SteadyTime deadline;  // the skill's wall-clock cap

  // run, decision id, purpose, task, system prompt, schema and the TaskContext basics.
  vlm::CompleteRequest request() const;
  // The shared placeholders: goal, and the goal's room affinities.
  std::map<std::string, std::string> prompt_values() const;
  std::string affinities_text() const;

  // Calls the model unless the decision is out of wall-clock or modelled time.
  slow::CallOutcome call(const vlm::CompleteRequest& request, Decision& decision) const;

  std::optional<dds::Sample<fsnav_msg_MemoryReply>> query_memory(fsnav_msg_MemoryQueryKind kind, int floor, double x,
                                                                 double y, uint32_t keyframe_id,
                                                                 int max_items) const;
};

// The decision every failure path returns.
Decision fallback(Decision decision, fsnav_msg_FallbackCause cause, const std::string& why);

void add_text(vlm::CompleteRequest& request, const std::string& text);
void add_image(vlm::CompleteRequest& request, const std::vector<uint8_t>& jpeg, const std::string& label,
               int floor, const fsnav_msg_OdomPose& pose);
std::vector<uint8_t> jpeg_of(const fsnav_msg_MemoryReply& reply);

// The loops (one file each).
Decision run_recovery(const LoopContext& loop, std::optional<StallState>& stall);
Decision run_distant_frontier(const LoopContext& loop);
Decision run_rescan(const LoopContext& loop, int& rescans_on_floor);
Decision run_floor_change(const LoopContext& loop);

}  // namespace fsnav::deliberator
