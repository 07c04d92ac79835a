// sim_bridge: the simulated robot and GPU workstation. Tool modes (--check, --render,
// --make-set, --sample-episodes) run and exit; otherwise it serves episodes over DDS.
#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "fsnav/common/service.hpp"
#include "fsnav/sim/cli.hpp"

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (auto code = fsnav::sim::run_tool(args)) return *code;
  return fsnav::run_service("sim_bridge", argc, argv, [](fsnav::ServiceNode& node) {
    node.run([] { std::this_thread::sleep_for(std::chrono::milliseconds(100)); });
  });
}
