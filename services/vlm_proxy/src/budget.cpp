#include "fsnav/vlm_proxy/budget.hpp"

#include <algorithm>

namespace fsnav::vlm_proxy {

RunLedger::Run& RunLedger::run(const std::string& run_id) {
  auto found = runs_.find(run_id);
  if (found != runs_.end()) return found->second;
  if (runs_.size() >= limits_.max_tracked_runs && !run_order_.empty()) {
    runs_.erase(run_order_.front());
    run_order_.pop_front();
  }
  run_order_.push_back(run_id);
  return runs_[run_id];
}

vlm::Refusal RunLedger::admit(const std::string& run_id, vlm::Purpose purpose, bool image_bearing) {
  std::lock_guard lock(mutex_);
  vlm::Counters& c = run(run_id).counters;
  if (c.disabled()) return vlm::REFUSAL_WATCHDOG;
  switch (purpose) {
    case vlm::PURPOSE_DELIBERATION:
      if (c.calls() >= limits_.deliberation_calls) return vlm::REFUSAL_CALL_BUDGET;
      if (image_bearing && c.image_calls() >= limits_.deliberation_image_calls) return vlm::REFUSAL_IMAGE_BUDGET;
      c.set_calls(c.calls() + 1);
      if (image_bearing) c.set_image_calls(c.image_calls() + 1);
      return vlm::REFUSAL_NONE;
    case vlm::PURPOSE_GATE:
      if (c.gate_calls() >= limits_.gate_calls) return vlm::REFUSAL_PURPOSE_CAP;
      c.set_gate_calls(c.gate_calls() + 1);
      return vlm::REFUSAL_NONE;
    case vlm::PURPOSE_FLOOR:
      if (c.floor_calls() >= limits_.floor_calls) return vlm::REFUSAL_PURPOSE_CAP;
      c.set_floor_calls(c.floor_calls() + 1);
      return vlm::REFUSAL_NONE;
    default:
      return vlm::REFUSAL_INVALID_REQUEST;
  }
}

void RunLedger::charge(const std::string& run_id, const std::string& decision_id, vlm::Purpose purpose, double seconds) {
  std::lock_guard lock(mutex_);
  Run& r = run(run_id);
  const double total = (r.decision_seconds[decision_id] += std::max(0.0, seconds));
  if (purpose == vlm::PURPOSE_DELIBERATION) r.counters.set_think_s(r.counters.think_s() + std::max(0.0, seconds));
  if (total > limits_.decision_limit_s) r.counters.set_disabled(true);
}

double RunLedger::decision_time_left(const std::string& run_id, const std::string& decision_id) const {
  std::lock_guard lock(mutex_);
  const auto found = runs_.find(run_id);
  if (found == runs_.end()) return limits_.decision_limit_s;
  const auto decision = found->second.decision_seconds.find(decision_id);
  const double spent = decision == found->second.decision_seconds.end() ? 0.0 : decision->second;
  return std::max(0.0, limits_.decision_limit_s - spent);
}

vlm::Counters RunLedger::counters(const std::string& run_id) const {
  std::lock_guard lock(mutex_);
  const auto found = runs_.find(run_id);
  return found == runs_.end() ? vlm::Counters() : found->second.counters;
}

}  // namespace fsnav::vlm_proxy
