#include "fsnav/vlm_proxy/proxy.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "fsnav/vlm_reply/parser.hpp"
#include "fsnav/vlm_reply/schemas.hpp"

namespace fsnav::vlm_proxy {

namespace {

std::optional<std::string> invalid(const vlm::CompleteRequest& r) {
  if (r.run_id().empty()) return "run_id is empty";
  if (r.decision_id().empty()) return "decision_id is empty";
  if (r.purpose() == vlm::PURPOSE_UNSPECIFIED || !vlm::Purpose_IsValid(r.purpose())) return "purpose is unspecified";
  if (r.task() == vlm::TASK_UNSPECIFIED || !vlm::Task_IsValid(r.task())) return "task is unspecified";
  if (r.parts().empty()) return "the request has no parts";
  for (const auto& part : r.parts()) {
    if (part.content_case() == vlm::Part::CONTENT_NOT_SET) return "a part has neither text nor image";
    if (part.has_image() && part.image().jpeg().empty()) return "an image part has no JPEG bytes";
  }
  return std::nullopt;
}

SteadyTime earlier(SteadyTime deadline, double seconds_from_now) {
  const auto cap = std::chrono::steady_clock::now() +
                   std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                       std::chrono::duration<double>(std::min(seconds_from_now, 1e7)));
  return std::min(deadline, cap);
}

}  // namespace

VlmProxy::VlmProxy(ProxyOptions options, std::shared_ptr<Backend> backend, const Clock& clock)
    : options_(std::move(options)), clock_(clock), ledger_(options_.limits), latency_(options_.latency_bounds_s) {
  if (!options_.record_path.empty()) recorder_.emplace(options_.record_path);
  const std::string name = backend->name();
  breakers_[name] = std::make_shared<CircuitBreaker>(options_.breaker, clock_);
  active_ = {std::move(backend), breakers_[name]};
}

VlmProxy::Active VlmProxy::active() const {
  std::lock_guard lock(active_mutex_);
  return active_;
}

std::string VlmProxy::backend_name() const { return active().backend->name(); }

std::string VlmProxy::swap(std::shared_ptr<Backend> backend) {
  std::lock_guard lock(active_mutex_);
  const std::string previous = active_.backend->name();
  auto& breaker = breakers_[backend->name()];
  if (!breaker) breaker = std::make_shared<CircuitBreaker>(options_.breaker, clock_);
  active_ = {std::move(backend), breaker};
  ++swaps_;
  spdlog::info("backend swapped: {} -> {} (swap {})", previous, active_.backend->name(), swaps_);
  return previous;
}

vlm::CompleteReply VlmProxy::refuse(const vlm::CompleteRequest& request, vlm::Refusal refusal, std::string message) {
  vlm::CompleteReply reply;
  reply.set_refusal(refusal);
  reply.set_message(std::move(message));
  *reply.mutable_counters() = ledger_.counters(request.run_id());
  {
    std::lock_guard lock(stats_mutex_);
    ++refusals_[vlm::Refusal_Name(refusal)];
  }
  spdlog::debug("refused run {} decision {}: {} ({})", request.run_id(), request.decision_id(),
                vlm::Refusal_Name(refusal), reply.message());
  return reply;
}

vlm::CompleteReply VlmProxy::complete(const vlm::CompleteRequest& request, const CallContext& context) {
  if (auto problem = invalid(request)) return refuse(request, vlm::REFUSAL_INVALID_REQUEST, *problem);
  const Active current = active();
  CircuitBreaker& breaker = *current.breaker;
  if (!breaker.try_acquire()) {
    return refuse(request, vlm::REFUSAL_BREAKER_OPEN, "the circuit breaker of backend " + current.backend->name() + " is open");
  }
  const bool images = image_bearing(request);
  const vlm::Refusal budget = ledger_.admit(request.run_id(), request.purpose(), images);
  if (budget != vlm::REFUSAL_NONE) {
    breaker.on_abandon();
    return refuse(request, budget, budget == vlm::REFUSAL_WATCHDOG ? "the watchdog disabled model calls for this run"
                                                              : "the run's budget for this purpose is spent");
  }
  {
    std::lock_guard lock(stats_mutex_);
    ++calls_;
    image_calls_ += images ? 1 : 0;
  }
  // The backend may not run past the caller's deadline nor past what the decision has left.
  CallContext bounded = context;
  bounded.deadline = earlier(context.deadline, ledger_.decision_time_left(request.run_id(), request.decision_id()));
  const BackendResult result = current.backend->complete(request, bounded);

  vlm::CompleteReply reply;
  reply.set_backend(current.backend->name());
  reply.set_latency_s(result.latency_s);
  finish(request, result, breaker, reply);
  latency_.record(current.backend->name(), request.purpose(), result.latency_s);
  if (recorder_) recorder_->record(request, result);

  const bool was_disabled = ledger_.counters(request.run_id()).disabled();
  ledger_.charge(request.run_id(), request.decision_id(), request.purpose(), result.latency_s);
  *reply.mutable_counters() = ledger_.counters(request.run_id());
  if (!was_disabled && reply.counters().disabled()) {
    spdlog::warn("watchdog: decision {} of run {} passed {:.0f} s; model calls disabled for the run",
                 request.decision_id(), request.run_id(), options_.limits.decision_limit_s);
  }
  return reply;
}

void VlmProxy::finish(const vlm::CompleteRequest& request, const BackendResult& result, CircuitBreaker& breaker,
                      vlm::CompleteReply& reply) {
  const BreakerState before = breaker.state();
  vlm::Refusal refusal = vlm::REFUSAL_NONE;
  switch (result.status) {
    case BackendStatus::Ok:
      // A reply that does not parse is the model's fault, not an outage: the breaker closes.
      breaker.on_success();
      break;
    case BackendStatus::Error:
      breaker.on_failure();
      refusal = vlm::REFUSAL_BACKEND_ERROR;
      break;
    case BackendStatus::Timeout:
      breaker.on_failure();
      refusal = vlm::REFUSAL_TIMEOUT;
      break;
    case BackendStatus::Cancelled:
      breaker.on_abandon();
      refusal = vlm::REFUSAL_TIMEOUT;
      break;
    case BackendStatus::Rejected:
      breaker.on_abandon();
      refusal = vlm::REFUSAL_INVALID_REQUEST;
      break;
  }
  if (breaker.state() != before) {
    spdlog::info("breaker of backend {}: {} -> {}", reply.backend(), to_string(before), to_string(breaker.state()));
  }
  if (refusal != vlm::REFUSAL_NONE) {
    reply.set_refusal(refusal);
    reply.set_message(result.message);
    std::lock_guard lock(stats_mutex_);
    ++refusals_[vlm::Refusal_Name(refusal)];
    return;
  }
  reply.set_text(result.text);
  auto parsed = vlm_reply::parse_reply(result.text);
  if (!parsed) {
    reply.set_message("unparsable reply: " + parsed.error());
    return;
  }
  if (auto wrong = vlm_reply::check_task_reply(request.task(), *parsed)) {
    reply.set_message("reply does not fit the " + std::string(vlm_reply::task_name(request.task())) + " schema: " + *wrong);
    return;
  }
  reply.set_json(parsed->dump());
  reply.set_parsed(true);
}

vlm::StatsReply VlmProxy::stats() const {
  vlm::StatsReply out;
  {
    std::lock_guard lock(active_mutex_);
    out.set_backend(active_.backend->name());
    out.set_swaps(swaps_);
    for (const auto& [name, breaker] : breakers_) {
      (*out.mutable_breaker_state())[name] = std::string(to_string(breaker->state()));
    }
  }
  {
    std::lock_guard lock(stats_mutex_);
    out.set_calls(calls_);
    out.set_image_calls(image_calls_);
    for (const auto& [name, count] : refusals_) (*out.mutable_refusals())[name] = count;
  }
  for (auto& h : latency_.snapshot()) *out.add_latency() = std::move(h);
  return out;
}

}  // namespace fsnav::vlm_proxy
