#pragma once
// The memory_store's DDS face, without DDS I/O: converts the IDL samples of
// fsnav/memory/{keyframe,observation} into validated writes, follows fsnav/episode/spec
// (a new episode id resets the memory; ablation.semantic_grid = false disables the grid's
// reads), counts rejected writes by reason, and answers fsnav/memory/query samples.
#include <array>
#include <cstdint>
#include <string>

#include "fsnav.h"
#include "fsnav/memory/coordinate_memory.hpp"

namespace fsnav::memory {

struct ResetEvent {
  std::string previous_episode;
  size_t keyframes = 0;  // what the previous episode left in the store
  size_t cells = 0;
  size_t bytes = 0;
};

class MemoryService {
 public:
  explicit MemoryService(MemoryConfig config) : memory_(std::move(config)) {}

  // Resets when the episode id differs from the current one; returns what was dropped.
  std::optional<ResetEvent> on_episode(const fsnav_msg_EpisodeSpec& spec);
  WriteOutcome on_keyframe(const fsnav_msg_Keyframe& keyframe);
  WriteOutcome on_observation(const fsnav_msg_SemanticObservation& observation);

  // Fills everything but request_id and requester (the Replier addresses the reply).
  void answer(const fsnav_msg_MemoryQuery& query, fsnav_msg_MemoryReply& reply) const;

  uint64_t rejected(RejectReason reason) const { return rejected_[static_cast<size_t>(reason)]; }
  uint64_t rejected_total() const;
  const std::string& episode_id() const { return episode_id_; }
  const CoordinateMemory& memory() const { return memory_; }

 private:
  WriteOutcome check_episode(const char* episode_id);
  WriteOutcome counted(WriteOutcome outcome);

  CoordinateMemory memory_;
  std::string episode_id_;  // empty until the first episode spec or write
  std::string run_id_;      // a later run may replay the same episode id: a new episode too
  std::array<uint64_t, kRejectReasonCount> rejected_{};
};

}  // namespace fsnav::memory
