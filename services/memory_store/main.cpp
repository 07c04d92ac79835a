// memory_store: the coordinate-anchored memory of DESIGN.md §3 behind its DDS topics
// (fsnav/memory/memory_node.hpp).
#include <spdlog/spdlog.h>

#include "fsnav/common/config.hpp"
#include "fsnav/common/service.hpp"
#include "fsnav/memory/memory_config.hpp"
#include "fsnav/memory/memory_node.hpp"

int main(int argc, char** argv) {
  return fsnav::run_service("memory_store", argc, argv, [](fsnav::ServiceNode& node) {
    const fsnav::memory::MemoryConfig config =
        fsnav::memory::load_memory_config(fsnav::Config::load(node.config_path("memory_store.yaml")));
    fsnav::memory::MemoryNode memory(node.participant(), config);
    spdlog::info("memory ready: {} floors x {} keyframes, {} object categories, {} room types",
                 config.keyframes.max_floors, config.keyframes.per_floor_capacity, config.object_categories.size(),
                 config.room_types.size());
    node.run([&] { memory.poll(); });
  });
}
