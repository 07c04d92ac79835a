#pragma once
// Polls a condition until it holds or a timeout passes: for discovery-style waits where
// no DDS status condition fits (matched counts, liveliness, files appearing).
#include <chrono>
#include <thread>

namespace fsnav {

template <class Predicate>
bool wait_until(Predicate condition, std::chrono::milliseconds timeout,
                std::chrono::milliseconds period = std::chrono::milliseconds(5)) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!condition()) {
    if (std::chrono::steady_clock::now() >= until) return false;
    std::this_thread::sleep_for(period);
  }
  return true;
}

}  // namespace fsnav
