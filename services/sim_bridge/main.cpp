// sim_bridge: the simulated robot and GPU workstation. Tool modes (--check, --render,
// --make-set, --sample-episodes) run and exit; otherwise it serves episodes over DDS.
#include <chrono>
#include <string>
#include <vector>

#include "fsnav/common/config.hpp"
#include "fsnav/common/service.hpp"
#include "fsnav/sim/cli.hpp"
#include "fsnav/sim/service.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (auto code = fsnav::sim::run_tool(args)) return *code;
  return fsnav::run_service("sim_bridge", argc, argv, [](fsnav::ServiceNode& node) {
    auto settings = fsnav::sim::load_sim_settings(fsnav::Config::load(node.config_path("sim_bridge.yaml")));
    auto perception = fsnav::sim::load_perception_params(fsnav::Config::load(node.config_path("perception.yaml")));
    fsnav::sim::SimService sim(node.participant(), std::move(settings), std::move(perception));
    node.run([&] { sim.poll(std::chrono::milliseconds(50)); });
  });
}
