#include "fsnav/reactive_base/triggers.hpp"

#include <numeric>

namespace fsnav::reactive_base {

bool ContactStallDetector::update(long step, uint64_t collisions, bool suspended) {
  const int contact = last_collisions_ && collisions > *last_collisions_ ? 1 : 0;
  last_collisions_ = collisions;
  if (suspended) {
    window_.clear();
    sum_ = 0;
    latched_ = false;
    return false;
  }
  window_.push_back(contact);
  sum_ += contact;
  if (static_cast<int>(window_.size()) > config_.contact_window) {
    sum_ -= window_.front();
    window_.pop_front();
  }
  if (sum_ < config_.contact_threshold) {
    latched_ = false;  // the stall is over: the next one is a new rising edge
    return false;
  }
  if (latched_) return false;
  if (last_fired_ && step - *last_fired_ < config_.contact_cooldown) return false;
  latched_ = true;
  last_fired_ = step;
  return true;
}

bool DisplacementDetector::update(long step, const Eigen::Vector2d& position, bool moving_forward, bool suspended) {
  if (suspended) {
    window_.clear();
    latched_ = false;
    return false;
  }
  window_.push_back(Sample{position, moving_forward});
  if (static_cast<int>(window_.size()) > config_.displacement_window) window_.pop_front();
  if (static_cast<int>(window_.size()) < config_.displacement_window) return false;
  const double moved = (window_.back().position - window_.front().position).norm();
  if (moved >= config_.displacement_min_m) {
    latched_ = false;
    return false;
  }
  const long forward = std::count_if(window_.begin(), window_.end(), [](const Sample& s) { return s.forward; });
  if (forward * 2 < static_cast<long>(window_.size())) return false;  // turning in place is not a stall
  if (latched_) return false;
  if (last_fired_ && step - *last_fired_ < config_.contact_cooldown) return false;
  latched_ = true;
  last_fired_ = step;
  return true;
}

bool RetriggerGate::allowed(TriggerKind kind, long step) const {
  const auto& last = last_[static_cast<size_t>(kind)];
  return !last || step - *last >= min_gap_;
}

void RetriggerGate::record(TriggerKind kind, long step) {
  last_[static_cast<size_t>(kind)] = step;
  ++counts_[static_cast<size_t>(kind)];
}

uint64_t RetriggerGate::total() const { return std::accumulate(counts_.begin(), counts_.end(), uint64_t{0}); }

bool distant_frontier(double nearest_frontier_m, double far_distance_m) { return nearest_frontier_m > far_distance_m; }

}  // namespace fsnav::reactive_base
