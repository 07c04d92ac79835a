#pragma once
// memory_store's DDS adapter: wires the topics of DESIGN.md §3 to the coordinate-anchored
// memory (MemoryService). Every handler first follows the episode, so writes of a new
// episode never meet the old one; a query waits in the QueryQueue for the writes of its step.
#include <memory>

#include "fsnav/common/dds/participant.hpp"
#include "fsnav/memory/memory_config.hpp"

namespace fsnav::memory {

class MemoryNode {
 public:
  MemoryNode(dds::Participant& participant, const MemoryConfig& config);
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

}  // namespace fsnav::memory
