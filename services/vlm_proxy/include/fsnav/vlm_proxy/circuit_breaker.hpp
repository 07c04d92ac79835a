#pragma once
// Circuit breaker of one backend: `failure_threshold` consecutive failures (timeouts
// included) open it; after `cooldown_s` on the injected clock one caller gets a half-open
// probe; the probe's success closes it, its failure opens it for another cool-down.
#include <mutex>
#include <string_view>

#include "fsnav/common/clock.hpp"

namespace fsnav::vlm_proxy {

enum class BreakerState { Closed, Open, HalfOpen };
std::string_view to_string(BreakerState state);

struct BreakerSettings {
  int failure_threshold = 3;
  double cooldown_s = 30.0;
};

class CircuitBreaker {
 public:
  CircuitBreaker(BreakerSettings settings, const Clock& clock) : settings_(settings), clock_(clock) {}

  // True when the call may go to the backend. In half-open state only the caller that
  // turned the breaker half-open gets true, until it reports back.
  bool try_acquire();
  void on_success();
  void on_failure();
  // The acquired call never reached the backend (refused by a budget, cancelled by the
  // client): a half-open probe is handed back so the next caller can probe.
  void on_abandon();

  BreakerState state() const;
  int consecutive_failures() const;

 private:
  void open_now();

  BreakerSettings settings_;
  const Clock& clock_;
  mutable std::mutex mutex_;
  BreakerState state_ = BreakerState::Closed;
  int consecutive_failures_ = 0;
  double opened_at_s_ = 0.0;
};

}  // namespace fsnav::vlm_proxy
