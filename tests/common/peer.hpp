#pragma once
// Starts the dds_peer helper process for a test and stops it when the test ends.
#include <chrono>
#include <string>
#include <thread>

#include "fsnav/common/process.hpp"
#include "fsnav/common/wait.hpp"

namespace fsnav_test {

// `stdout_file`: where the peer's standard output goes (the silent replier names there each
// request it took), empty: inherited.
inline fsnav::Process start_peer(int domain, const std::string& mode, const std::string& stdout_file = "") {
  fsnav::ProcessSpec spec;
  spec.program = std::string(FSNAV_BIN_DIR) + "/fsnav_test_dds_peer";
  spec.args = {std::to_string(domain), mode};
  spec.stdout_file = stdout_file;
  return fsnav::Process(spec);
}

// Polls `condition` every 5 ms until it holds or `timeout` passes.
template <class F>
bool eventually(F condition, std::chrono::milliseconds timeout) {
  return fsnav::wait_until(condition, timeout);
}

}  // namespace fsnav_test
