#include "fsnav/vlm_proxy/circuit_breaker.hpp"

namespace fsnav::vlm_proxy {

std::string_view to_string(BreakerState state) {
  switch (state) {
    case BreakerState::Closed: return "closed";
    case BreakerState::Open: return "open";
    case BreakerState::HalfOpen: return "half_open";
  }
  return "unknown";
}

bool CircuitBreaker::try_acquire() {
  std::lock_guard lock(mutex_);
  switch (state_) {
    case BreakerState::Closed:
      return true;
    case BreakerState::HalfOpen:
      return false;  // the probe is out
    case BreakerState::Open:
      if (clock_.now_s() - opened_at_s_ < settings_.cooldown_s) return false;
      state_ = BreakerState::HalfOpen;
      return true;
  }
  return false;
}

void CircuitBreaker::on_success() {
  std::lock_guard lock(mutex_);
  state_ = BreakerState::Closed;
  consecutive_failures_ = 0;
}

void CircuitBreaker::on_failure() {
  std::lock_guard lock(mutex_);
  ++consecutive_failures_;
  if (state_ == BreakerState::HalfOpen || consecutive_failures_ >= settings_.failure_threshold) open_now();
}

void CircuitBreaker::on_abandon() {
  std::lock_guard lock(mutex_);
  // opened_at_s_ is kept: the cool-down has already passed, so the next caller probes.
  if (state_ == BreakerState::HalfOpen) state_ = BreakerState::Open;
}

void CircuitBreaker::open_now() {
  state_ = BreakerState::Open;
  opened_at_s_ = clock_.now_s();
}

BreakerState CircuitBreaker::state() const {
  std::lock_guard lock(mutex_);
  return state_;
}

int CircuitBreaker::consecutive_failures() const {
  std::lock_guard lock(mutex_);
  return consecutive_failures_;
}

}  // namespace fsnav::vlm_proxy
