#pragma once
// fsnav-map's command line, as a function so tests can run it:
//   fsnav-map EPISODE_LOG --out PNG [--floor F] [--episode ID] [--building PATH] [--buildings DIR]
// EPISODE_LOG is one episode's log directory; with --episode ID it is the directory of all
// episode logs and the episode's own is found by its id (as the base names it).
#include <ostream>
#include <string>
#include <vector>

namespace fsnav::map {

// Returns the exit code: 0 written (or the usage printed for --help), 1 a log/building/render
// error, 2 a usage error (the shared parser's, fsnav/common/command_line.hpp).
int run_map_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

}  // namespace fsnav::map
