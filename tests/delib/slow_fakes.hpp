#pragma once
// Scripted ports for the slow layer's tests: a model that answers from a queue and records
// every request, and a memory answered by a function of the query.
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include "fsnav/slow/ports.hpp"

namespace fsnav::testing {

inline vlm::CompleteReply json_reply(const std::string& json, double latency_s = 2.0) {
  vlm::CompleteReply r;
  r.set_text(json);
  r.set_json(json);
  r.set_parsed(true);
  r.set_backend("scripted");
  r.set_latency_s(latency_s);
  return r;
}

inline vlm::CompleteReply prose_reply(const std::string& text) {
  vlm::CompleteReply r;
  r.set_text(text);
  r.set_parsed(false);
  r.set_latency_s(1.5);
  return r;
}

inline vlm::CompleteReply refusal(vlm::Refusal why, double latency_s = 0.0) {
  vlm::CompleteReply r;
  r.set_refusal(why);
  r.set_message(vlm::Refusal_Name(why));
  r.set_latency_s(latency_s);
  r.mutable_counters();  // every reply of the proxy carries the run's counters
  return r;
}

class ScriptedModel : public slow::ModelPort {
 public:
  std::deque<vlm::CompleteReply> replies;
  std::vector<vlm::CompleteRequest> requests;

  vlm::CompleteReply complete(const vlm::CompleteRequest& request, slow::SteadyTime) override {
    requests.push_back(request);
    if (replies.empty()) return refusal(vlm::REFUSAL_BACKEND_ERROR);
    vlm::CompleteReply next = replies.front();
    replies.pop_front();
    return next;
  }
};

class FakeMemory : public slow::MemoryPort {
 public:
  using Answer = std::function<std::optional<dds::Sample<fsnav_msg_MemoryReply>>(const fsnav_msg_MemoryQuery&)>;
  Answer answer;
  std::vector<fsnav_msg_MemoryQueryKind> kinds;

  std::optional<dds::Sample<fsnav_msg_MemoryReply>> query(fsnav_msg_MemoryQuery& q) override {
    kinds.push_back(q.kind);
    if (!answer) return std::nullopt;
    return answer(q);
  }
};

}  // namespace fsnav::testing
