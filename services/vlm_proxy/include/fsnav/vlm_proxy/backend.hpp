#pragma once
// One interface for every model backend (sim, openai, replay). Implementations are
// shared by concurrent calls and must be thread-safe.
#include <chrono>
#include <functional>
#include <string>

#include "vlm.pb.h"

namespace fsnav::vlm_proxy {

using SteadyTime = std::chrono::steady_clock::time_point;

struct CallContext {
  SteadyTime deadline;               // the caller's deadline (or the watchdog's, if sooner)
  std::function<bool()> cancelled;   // the client gave up; may be empty

  bool is_cancelled() const { return cancelled && cancelled(); }
  double seconds_left() const {
    return std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
  }
};

enum class BackendStatus {
  Ok,         // `text` holds the model's reply (which may still be unparsable)
  Error,      // the backend failed; `message` says how
  Timeout,    // no reply before the deadline
  Cancelled,  // the client cancelled; not the backend's fault
  Rejected,   // the backend is healthy but cannot answer this request (a stale episode): no breaker change
};

struct BackendResult {
  BackendStatus status = BackendStatus::Error;
  std::string text;
  double latency_s = 0.0;  // modelled seconds (sim) or measured seconds (real backends)
  std::string message;
};

class Backend {
 public:
  virtual ~Backend() = default;
  virtual const std::string& name() const = 0;
  virtual BackendResult complete(const vlm::CompleteRequest& request, const CallContext& context) = 0;
};

inline bool image_bearing(const vlm::CompleteRequest& request) {
  for (const auto& part : request.parts()) {
    if (part.has_image()) return true;
  }
  return false;
}

inline int image_count(const vlm::CompleteRequest& request) {
  int n = 0;
  for (const auto& part : request.parts()) n += part.has_image() ? 1 : 0;
  return n;
}

}  // namespace fsnav::vlm_proxy
