// reactive_base: the fast layer of DESIGN.md §1. Wires the command line, the configuration
// and the episode log directory to the DDS adapter (fsnav/reactive_base/base_node.hpp).
#include <spdlog/spdlog.h>

#include "fsnav/common/config.hpp"
#include "fsnav/common/service.hpp"
#include "fsnav/reactive_base/base_node.hpp"
#include "fsnav/reactive_base/config.hpp"

int main(int argc, char** argv) {
  const fsnav::ServiceUsage usage{
      {{"--episode-log-dir", "DIR", "episode logs for fsnav-map go to DIR, over episode_log.dir; \"\" turns them off"}},
      "Reads reactive_base.yaml of the --config-dir."};
  return fsnav::run_service("reactive_base", usage, argc, argv, [](fsnav::ServiceNode& node) {
    const fsnav::Config file = fsnav::Config::load(node.config_path("reactive_base.yaml"));
    const auto config = fsnav::reactive_base::load_reactive_config(file);
    const std::string episode_log_dir = fsnav::reactive_base::prepare_episode_log_dir(
        file, config.episode_log, node.options().command_line.value("--episode-log-dir"), node.options().log_dir);
    if (!episode_log_dir.empty()) spdlog::info("episode logs go to {}", episode_log_dir);
    fsnav::reactive_base::BaseNode base(node.participant(), config, episode_log_dir);
    node.run([&] { base.tick(); });
    base.finish();
  });
}
