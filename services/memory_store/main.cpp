// memory_store: the coordinate-anchored memory of DESIGN.md §3 behind its DDS topics
// (fsnav/memory_store/memory_node.hpp).
#include <spdlog/spdlog.h>

#include "fsnav/common/config.hpp"
#include "fsnav/common/service.hpp"
#include "fsnav/episode_log/log_dir.hpp"
#include "fsnav/memory_store/memory_config.hpp"
#include "fsnav/memory_store/memory_node.hpp"

int main(int argc, char** argv) {
  const fsnav::ServiceUsage usage{
      {{"--episode-log-dir", "DIR", "each episode's 3-D map (map3d.bt) goes to DIR/<episode>/, over episode_log.dir; "
                                    "\"\" turns it off"}},
      "Reads memory_store.yaml of the --config-dir."};
  return fsnav::run_service("memory_store", usage, argc, argv, [](fsnav::ServiceNode& node) {
    const fsnav::Config file = fsnav::Config::load(node.config_path("memory_store.yaml"));
    const fsnav::memory_store::MemoryConfig config = fsnav::memory_store::load_memory_config(file);
    const std::string episode_log_dir = fsnav::episode_log::prepare_episode_log_dir(
        file, config.episode_log, node.options().command_line.value("--episode-log-dir"), node.options().log_dir);
    fsnav::memory_store::MemoryNode memory(node.participant(), config, episode_log_dir);
    spdlog::info("memory ready: {} floors x {} keyframes, {} object categories, {} room types",
                 config.keyframes.max_floors, config.keyframes.per_floor_capacity, config.object_categories.size(),
                 config.room_types.size());
    node.run([&] { memory.poll(); });
  });
}
