#pragma once
// One model call as the slow layer sees it: send, map every refusal and transport failure
// to a FallbackCause, validate the reply against the skill's schema, and tally what the
// call cost (calls, image-bearing calls, modelled seconds).
#include <nlohmann/json.hpp>

#include <string>

#include "fsnav/slow/ports.hpp"

namespace fsnav::slow {

// What one decision spent; goes into the Command so the base can accumulate it.
struct DecisionTally {
  unsigned calls = 0;
  unsigned image_calls = 0;
  double think_s = 0;
};

struct CallOutcome {
  nlohmann::json reply;  // the validated JSON object; null unless ok()
  fsnav_msg_FallbackCause cause = fsnav_msg_FALLBACK_NONE;
  std::string detail;    // why it failed, for the log and the rationale
  bool ok() const { return cause == fsnav_msg_FALLBACK_NONE; }
};

// The FallbackCause of a proxy refusal (REFUSAL_NONE → FALLBACK_NONE).
fsnav_msg_FallbackCause fallback_of(vlm::Refusal refusal);
const char* to_string(fsnav_msg_FallbackCause cause);

// True when the proxy admitted the call and so counted it against the run's budget
// (false for a transport failure: the proxy never saw the call).
bool counted_by_proxy(const vlm::CompleteReply& reply);

bool has_image(const vlm::CompleteRequest& request);

// Calls `model`, adds the cost to `tally`, and validates the reply against `schema`
// (a JSON-schema subset; see schema_check.hpp).
CallOutcome call_model(ModelPort& model, const vlm::CompleteRequest& request, const nlohmann::json& schema,
                       SteadyTime deadline, DecisionTally& tally);

}  // namespace fsnav::slow
