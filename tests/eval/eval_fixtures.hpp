#pragma once
// Hand-built results records for fsnav-eval's tests.
#include <string>

#include "fsnav/eval/record.hpp"

namespace fsnav::eval::testing {

inline EpisodeRecord finished(const std::string& episode, const std::string& arm, FailureClass failure,
                              double spl = 0.0) {
  EpisodeRecord r;
  r.episode_id = episode;
  r.arm = arm;
  r.benchmark = "bench";
  r.building = "B";
  r.goal = "chair";
  r.success = failure == FailureClass::None;
  r.spl = r.success ? spl : 0.0;
  r.failure = failure;
  r.steps = 100;
  return r;
}

inline EpisodeRecord errored(const std::string& episode, const std::string& arm) {
  EpisodeRecord r;
  r.episode_id = episode;
  r.arm = arm;
  r.benchmark = "bench";
  r.error = "timeout";
  return r;
}

}  // namespace fsnav::eval::testing
