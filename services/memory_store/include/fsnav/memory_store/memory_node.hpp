#pragma once
// memory_store's DDS adapter: wires the topics of DESIGN.md §3 to the coordinate-anchored
// memory (MemoryService). Every handler first follows the episode, so writes of a new
// episode never meet the old one; a query waits in the QueryQueue for the writes of its step.
// Leaving an episode (a new one, or shutdown) saves its 3-D map into the episode log.
#include <memory>

#include "fsnav/common/dds/participant.hpp"
#include "fsnav/memory_store/memory_config.hpp"

namespace fsnav::memory_store {

class MemoryNode {
 public:
  // `episode_log_dir`: where each episode's 3-D map is saved when the memory leaves it
  // (MapArchive); empty: not saved.
  MemoryNode(dds::Participant& participant, const MemoryConfig& config, std::string episode_log_dir = {});
  ~MemoryNode();
  MemoryNode(const MemoryNode&) = delete;
  MemoryNode& operator=(const MemoryNode&) = delete;

  // Handles whatever arrived, waiting at most 100 ms (5 ms while a query waits for writes),
  // then answers the queries that are ready.
  void poll();

 private:
  struct Io;  // the service, the DDS entities and the waitset wired to them
  std::unique_ptr<Io> io_;
};

}  // namespace fsnav::memory_store
