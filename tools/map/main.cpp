// fsnav-map: the top-down picture of one episode from the reactive base's episode log.
#include <iostream>

#include "fsnav/map/cli.hpp"

int main(int argc, char** argv) {
  return fsnav::map::run_map_cli(std::vector<std::string>(argv + 1, argv + argc), std::cout, std::cerr);
}
