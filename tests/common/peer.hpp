#pragma once
// Starts the dds_peer helper process for a test and stops it when the test ends.
#include <chrono>
#include <string>
#include <thread>

#include "fsnav/common/process.hpp"
#include "fsnav/common/wait.hpp"

namespace fsnav_test {

inline fsnav::Process start_peer(int domain, const std::string& mode) {
  fsnav::ProcessSpec spec;
  spec.program = std::string(FSNAV_BIN_DIR) + "/fsnav_test_dds_peer";
  spec.args = {std::to_string(domain), mode};
  return fsnav::Process(spec);
}

// Polls `condition` every 5 ms until it holds or `timeout` passes.
template <class F>
bool eventually(F condition, std::chrono::milliseconds timeout) {
  return fsnav::wait_until(condition, timeout);
}

}  // namespace fsnav_test
