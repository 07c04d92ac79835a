#pragma once
// The two ports of the slow layer (verification gate and deliberator): the model behind
// the VLM proxy and the coordinate-anchored memory. The loops are written against these
// so that tests drive them with scripted fakes; the real adapters are thin.
#include <chrono>
#include <optional>
#include <string>

#include "fsnav.h"
#include "fsnav/common/dds/sample.hpp"
#include "fsnav/common/topics.hpp"
#include "vlm.pb.h"

namespace fsnav::slow {

using SteadyTime = std::chrono::steady_clock::time_point;

// Completes one request before `deadline`. Never throws: a transport failure is a reply
// with refusal REFUSAL_TIMEOUT or REFUSAL_BACKEND_ERROR.
class ModelPort {
 public:
  virtual ~ModelPort() = default;
  virtual vlm::CompleteReply complete(const vlm::CompleteRequest& request, SteadyTime deadline) = 0;
};

// Answers one memory query; nullopt when the memory did not answer (absent, timed out).
class MemoryPort {
 public:
  virtual ~MemoryPort() = default;
  virtual std::optional<dds::Sample<fsnav_msg_MemoryReply>> query(fsnav_msg_MemoryQuery& query) = 0;
};

// The proxy's per-run budgets are keyed by this: one episode of one arm of one run, so
// that two arms replaying the same episode never share a budget.
std::string proxy_run_key(const std::string& run_id, const std::string& arm, const std::string& episode_id);

}  // namespace fsnav::slow
