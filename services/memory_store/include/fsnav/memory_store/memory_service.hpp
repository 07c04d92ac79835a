#pragma once
// The memory_store's DDS face, without DDS I/O: converts the IDL samples of
// fsnav/memory/{keyframe,observation} into validated writes, follows fsnav/episode/spec
// (a new episode id resets the memory; ablation.semantic_grid = false disables the grid's
// reads), counts rejected writes by reason, and answers fsnav/memory/query samples.
#include <array>
#include <cstdint>
#include <string>

#include "fsnav.h"
#include "fsnav/memory_store/coordinate_memory.hpp"

namespace fsnav::memory_store {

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
  // True when `spec` ends the episode the memory holds (on_episode would reset it).
  bool leaves_episode(const fsnav_msg_EpisodeSpec& spec) const;
  WriteOutcome on_keyframe(const fsnav_msg_Keyframe& keyframe);
  WriteOutcome on_observation(const fsnav_msg_SemanticObservation& observation);

  // True once the writes a query of step k must see are in: the query's episode, an
  // observation of a step >= k and the keyframe it names. The base writes them before it
  // triggers the deliberator, but DDS orders samples per topic only, so a query can
  // overtake them. A query of a negative step waits for nothing.
  bool writes_arrived_for(const fsnav_msg_MemoryQuery& query) const;

  // Fills everything but request_id and requester (the Replier addresses the reply).
  void answer(const fsnav_msg_MemoryQuery& query, fsnav_msg_MemoryReply& reply) const;

  uint64_t rejected(RejectReason reason) const { return rejected_[static_cast<size_t>(reason)]; }
  uint64_t rejected_total() const;
  const std::string& episode_id() const { return episode_id_; }
  const CoordinateMemory& memory() const { return memory_; }

 private:
  WriteOutcome check_episode(const char* episode_id);
  WriteOutcome counted(WriteOutcome outcome);

  // What arrived of the current episode, rejected writes included (they will not improve).
  struct ArrivedWrites {
    long newest_observation_step = -1;
    unsigned long keyframe_of_newest_observation = 0;  // of an applied observation; 0 = none
    unsigned long newest_keyframe_id = 0;
  };

  CoordinateMemory memory_;
  ArrivedWrites arrived_;
  std::string episode_id_;  // empty until the first episode spec or write
  std::string run_id_;      // a later run may replay the same episode id: a new episode too
  std::string previous_episode_id_;  // the one before: its last writes may come after the switch
  std::array<uint64_t, kRejectReasonCount> rejected_{};
};

}  // namespace fsnav::memory_store
