#pragma once
// The proxy's logic, independent of the gRPC transport: validation, breaker, budgets
// (checked and counted before dispatch), the per-decision watchdog, the call, parsing,
// statistics, and the atomic backend swap (in-flight calls finish on the backend they
// started with: each call holds its own shared_ptr).
#include <atomic>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "fsnav/common/clock.hpp"
#include "fsnav/vlm_proxy/backend.hpp"
#include "fsnav/vlm_proxy/budget.hpp"
#include "fsnav/vlm_proxy/circuit_breaker.hpp"
#include "fsnav/vlm_proxy/latency_histogram.hpp"
#include "fsnav/vlm_proxy/replay_backend.hpp"

namespace fsnav::vlm_proxy {

struct ProxyOptions {
  BudgetLimits limits;
  BreakerSettings breaker;
  std::vector<double> latency_bounds_s{0.5, 1, 2, 4, 8, 16, 32, 64, 128};
  std::string record_path;  // empty: no recording
};

class VlmProxy {
 public:
  VlmProxy(ProxyOptions options, std::shared_ptr<Backend> backend, const Clock& clock);

  vlm::CompleteReply complete(const vlm::CompleteRequest& request, const CallContext& context);
  vlm::Counters run_counters(const std::string& run_id) const { return ledger_.counters(run_id); }
  vlm::StatsReply stats() const;

  // Installs `backend`; returns the name of the one it replaced. Logged.
  std::string swap(std::shared_ptr<Backend> backend);
  std::string backend_name() const;

 private:
  struct Active {
    std::shared_ptr<Backend> backend;
    std::shared_ptr<CircuitBreaker> breaker;
  };
  Active active() const;
  vlm::CompleteReply refuse(const vlm::CompleteRequest& request, vlm::Refusal refusal, std::string message);
  void finish(const vlm::CompleteRequest& request, const BackendResult& result, CircuitBreaker& breaker,
              vlm::CompleteReply& reply);

  ProxyOptions options_;
  const Clock& clock_;
  RunLedger ledger_;
  LatencyHistograms latency_;
  std::optional<CallRecorder> recorder_;

  mutable std::mutex active_mutex_;
  Active active_;
  std::map<std::string, std::shared_ptr<CircuitBreaker>> breakers_;  // per backend name, kept across swaps
  uint64_t swaps_ = 0;

  mutable std::mutex stats_mutex_;
  uint64_t calls_ = 0;
  uint64_t image_calls_ = 0;
  std::map<std::string, uint64_t> refusals_;
};

}  // namespace fsnav::vlm_proxy
