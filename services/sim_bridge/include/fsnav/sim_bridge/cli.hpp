#pragma once
// The sim_bridge tool modes: --check FILE, --render FILE ..., --make-set NAME --cache DIR
// [--config SETS.yaml], --sample-episodes FILE [--count N] [--seed S] [--protocol NAME].
#include <optional>
#include <vector>

#include "fsnav/common/command_line.hpp"

namespace fsnav::sim_bridge {

// The flags of the tool modes, which sim_bridge takes beside the standard service flags.
const std::vector<Flag>& tool_flags();

// Runs the tool mode `args` asks for and returns its exit code; nullopt when the arguments
// are for the service. A flag of a mode given without its mode is a usage error (exit 2).
// Output goes to stdout, errors to stderr.
std::optional<int> run_tool(const CommandLine& args);

}  // namespace fsnav::sim_bridge
