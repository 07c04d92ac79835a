#include "fsnav/slow/model_call.hpp"

#include "fsnav/common/fallback_causes.hpp"
#include "fsnav/vlm_reply/schema_check.hpp"

namespace fsnav::slow {

fsnav_msg_FallbackCause fallback_of(vlm::Refusal refusal) {
  switch (refusal) {
    case vlm::REFUSAL_NONE: return fsnav_msg_FALLBACK_NONE;
    case vlm::REFUSAL_CALL_BUDGET:
    case vlm::REFUSAL_IMAGE_BUDGET:
    case vlm::REFUSAL_PURPOSE_CAP: return fsnav_msg_FALLBACK_BUDGET;
    case vlm::REFUSAL_WATCHDOG: return fsnav_msg_FALLBACK_WATCHDOG;
    case vlm::REFUSAL_BREAKER_OPEN: return fsnav_msg_FALLBACK_BREAKER;
    case vlm::REFUSAL_TIMEOUT: return fsnav_msg_FALLBACK_TIMEOUT;
    default: return fsnav_msg_FALLBACK_OUTAGE;  // backend error, invalid request, unknown
  }
}

const char* to_string(fsnav_msg_FallbackCause cause) { return msg::fallback_cause_name(cause); }

bool counted_by_proxy(const vlm::CompleteReply& reply) {
  // Every reply of the proxy carries the run's counters; a backend error without them is
  // the client's own (the proxy was unreachable), so the proxy counted nothing.
  if (reply.refusal() == vlm::REFUSAL_BACKEND_ERROR && !reply.has_counters()) return false;
  // Refused before admission: nothing was spent. Everything else was admitted and counted.
  switch (reply.refusal()) {
    case vlm::REFUSAL_CALL_BUDGET:
    case vlm::REFUSAL_IMAGE_BUDGET:
    case vlm::REFUSAL_PURPOSE_CAP:
    case vlm::REFUSAL_WATCHDOG:
    case vlm::REFUSAL_BREAKER_OPEN:
    case vlm::REFUSAL_INVALID_REQUEST: return false;
    default: return true;
  }
}

bool has_image(const vlm::CompleteRequest& request) {
  for (const auto& part : request.parts()) {
    if (part.has_image()) return true;
  }
  return false;
}

CallOutcome call_model(ModelPort& model, const vlm::CompleteRequest& request, const nlohmann::json& schema,
                       SteadyTime deadline, DecisionTally& tally) {
  const vlm::CompleteReply reply = model.complete(request, deadline);
  if (counted_by_proxy(reply)) {
    ++tally.calls;
    if (has_image(request)) ++tally.image_calls;
    tally.think_s += reply.latency_s();
  }
  CallOutcome out;
  if (reply.refusal() != vlm::REFUSAL_NONE) {
    out.cause = fallback_of(reply.refusal());
    out.detail = vlm::Refusal_Name(reply.refusal()) + ": " + reply.message();
    return out;
  }
  if (!reply.parsed() || reply.json().empty()) {
    out.cause = fsnav_msg_FALLBACK_UNPARSABLE;
    out.detail = "reply is not JSON: " + reply.text().substr(0, 120);
    return out;
  }
  nlohmann::json parsed = nlohmann::json::parse(reply.json(), nullptr, false);
  if (parsed.is_discarded()) {
    out.cause = fsnav_msg_FALLBACK_UNPARSABLE;
    out.detail = "proxy json field is not JSON: " + reply.json().substr(0, 120);
    return out;
  }
  if (auto violation = vlm_reply::check_schema(schema, parsed)) {
    out.cause = fsnav_msg_FALLBACK_UNPARSABLE;
    out.detail = "reply breaks the skill's schema: " + *violation;
    return out;
  }
  out.reply = std::move(parsed);
  return out;
}

}  // namespace fsnav::slow
