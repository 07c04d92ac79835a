// deliberator: the slow layer's planner of DESIGN.md §1, §4 behind its DDS topics
// (fsnav/deliberator/deliberator_node.hpp).
#include <spdlog/spdlog.h>

#include "fsnav/common/config.hpp"
#include "fsnav/common/service.hpp"
#include "fsnav/deliberator/deliberator_node.hpp"
#include "fsnav/deliberator/settings.hpp"

int main(int argc, char** argv) {
  return fsnav::run_service("deliberator", argc, argv, [](fsnav::ServiceNode& node) {
    fsnav::deliberator::DeliberatorSettings settings = fsnav::deliberator::load_deliberator_settings(
        fsnav::Config::load(node.config_path("deliberator.yaml")), node.options().config_dir);
    if (!node.options().vlm_address.empty()) settings.proxy_address = node.options().vlm_address;
    const std::string proxy_address = settings.proxy_address, skills_dir = settings.skills_dir;
    fsnav::deliberator::DeliberatorNode deliberator(node.participant(), std::move(settings));
    spdlog::info("deliberator ready: proxy {}, skills {}", proxy_address, skills_dir);
    node.run([&] { deliberator.poll(); });
  });
}
