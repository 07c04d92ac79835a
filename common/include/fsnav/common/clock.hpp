#pragma once
// Time for the services: wall time, or the simulator's time published on its clock
// topic (fast mode adds modelled compute and model latency to sim time).
#include <atomic>
#include <chrono>

namespace fsnav {

class Clock {
 public:
  virtual ~Clock() = default;
  virtual double now_s() const = 0;
};

class WallClock final : public Clock {
 public:
  double now_s() const override {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  }
};

// Follows the sim's clock samples; never runs backwards.
class SimClock final : public Clock {
 public:
  double now_s() const override { return now_.load(); }
  void update(double sim_time_s) {
    double current = now_.load();
    while (sim_time_s > current && !now_.compare_exchange_weak(current, sim_time_s)) {
    }
  }
  void reset(double sim_time_s = 0.0) { now_.store(sim_time_s); }

 private:
  std::atomic<double> now_{0.0};
};

// A clock tests drive by hand.
class ManualClock final : public Clock {
 public:
  double now_s() const override { return now_; }
  void advance(double seconds) { now_ += seconds; }
  void set(double seconds) { now_ = seconds; }

 private:
  double now_ = 0.0;
};

}  // namespace fsnav
