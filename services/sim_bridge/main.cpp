// sim_bridge: the simulated robot and GPU workstation. Tool modes (--check, --render,
// --make-set, --sample-episodes) run and exit; otherwise it serves episodes over DDS.
#include <chrono>

#include "fsnav/common/config.hpp"
#include "fsnav/common/service.hpp"
#include "fsnav/sim_bridge/cli.hpp"
#include "fsnav/sim_bridge/service.hpp"

int main(int argc, char** argv) {
  const fsnav::ServiceUsage usage{
      fsnav::sim_bridge::tool_flags(),
      "Without a tool flag it serves episodes over DDS (sim_bridge.yaml and perception.yaml of the --config-dir).",
      fsnav::sim_bridge::run_tool};
  return fsnav::run_service("sim_bridge", usage, argc, argv, [](fsnav::ServiceNode& node) {
    auto settings = fsnav::sim_bridge::load_sim_settings(fsnav::Config::load(node.config_path("sim_bridge.yaml")));
    auto perception = fsnav::sim_bridge::load_perception_params(fsnav::Config::load(node.config_path("perception.yaml")));
    fsnav::sim_bridge::SimService sim(node.participant(), std::move(settings), std::move(perception));
    node.run([&] { sim.poll(std::chrono::milliseconds(50)); });
  });
}
