#pragma once
// Trigger detectors of DESIGN.md §4 / the paper's appendix table.
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <deque>
#include <optional>

#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/types.hpp"

namespace fsnav::reactive_base {

// Contact stall: Σ over the last W steps of 1[n_τ > n_{τ−1}] ≥ κ, with a rising-edge latch
// (one event per physical stall) and a cooldown. Suspended while deliberating: the window
// restarts so a pause is not mistaken for a stall.
class ContactStallDetector {
 public:
  explicit ContactStallDetector(const TriggerConfig& config) : config_(config) {}
  bool update(long step, uint64_t collisions, bool suspended);
  int window_sum() const { return sum_; }

 private:
  TriggerConfig config_;
  std::deque<int> window_;
  int sum_ = 0;
  std::optional<uint64_t> last_collisions_;
  bool latched_ = false;
  std::optional<long> last_fired_;
};

// No net displacement: over the last L steps, most of which tried to move forward, the robot
// ended less than d_min from where it started. Latched until it moves away, with the same
// cooldown, and suspended like the contact detector.
class DisplacementDetector {
 public:
  explicit DisplacementDetector(const TriggerConfig& config) : config_(config) {}
  bool update(long step, const Eigen::Vector2d& position, bool moving_forward, bool suspended);

 private:
  struct Sample {
    Eigen::Vector2d position;
    bool forward;
  };
  TriggerConfig config_;
  std::deque<Sample> window_;
  bool latched_ = false;
  std::optional<long> last_fired_;
};

// ≥ min_retrigger_steps between two events of the same loop, and the per-episode counts.
class RetriggerGate {
 public:
  explicit RetriggerGate(int min_gap_steps) : min_gap_(min_gap_steps) {}
  bool allowed(TriggerKind kind, long step) const;
  void record(TriggerKind kind, long step);
  uint64_t count(TriggerKind kind) const { return counts_[static_cast<size_t>(kind)]; }
  uint64_t total() const;

 private:
  int min_gap_;
  std::array<std::optional<long>, 5> last_{};
  std::array<uint64_t, 5> counts_{};
};

// The distance gate: even the nearest frontier lies beyond d_far.
bool distant_frontier(double nearest_frontier_m, double far_distance_m);

}  // namespace fsnav::reactive_base
