#pragma once
// Per-run call budgets and the per-decision watchdog (paper §Arbitration and Budget
// Control, appendix table). A call is counted when it is attempted: admit() checks and
// counts under one lock, so concurrent callers can never overshoot a cap.
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <string>
#include <unordered_map>

#include "vlm.pb.h"

namespace fsnav::vlm_proxy {

struct BudgetLimits {
  uint32_t deliberation_calls = 20;        // per run, all deliberative loops together
  uint32_t deliberation_image_calls = 10;  // of which image-bearing
  uint32_t gate_calls = 60;                // the verification gate's own cap
  uint32_t floor_calls = 4;                // the floor decision's own cap
  double decision_limit_s = 180.0;         // a decision over this disables the run
  size_t max_tracked_runs = 4096;          // oldest runs are forgotten beyond this
};

class RunLedger {
 public:
  explicit RunLedger(BudgetLimits limits) : limits_(limits) {}

  // REFUSAL_NONE and the call counted, or the refusal that applies (watchdog first,
  // then the purpose's caps). PURPOSE_UNSPECIFIED is REFUSAL_INVALID_REQUEST.
  vlm::Refusal admit(const std::string& run_id, vlm::Purpose purpose, bool image_bearing);

  // Charges `seconds` (modelled or measured) to the decision; when the decision's total
  // passes the limit the run is disabled. Deliberation seconds also add to think_s.
  void charge(const std::string& run_id, const std::string& decision_id, vlm::Purpose purpose, double seconds);

  // Seconds the decision may still spend before the watchdog fires (≥ 0).
  double decision_time_left(const std::string& run_id, const std::string& decision_id) const;

  vlm::Counters counters(const std::string& run_id) const;
  const BudgetLimits& limits() const { return limits_; }

 private:
  struct Run {
    vlm::Counters counters;
    std::unordered_map<std::string, double> decision_seconds;
  };
  Run& run(const std::string& run_id);  // creates, evicting the oldest run when full

  BudgetLimits limits_;
  mutable std::mutex mutex_;
  std::unordered_map<std::string, Run> runs_;
  std::deque<std::string> run_order_;
};

}  // namespace fsnav::vlm_proxy
