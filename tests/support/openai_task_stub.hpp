#pragma once
// An OpenAI-compatible server for tests that swap the proxy onto its `openai` backend: it
// answers each task (the response_format schema's name) with a reply that fits the task's
// schema, and a 400 for a task it does not know (counted). Also reads fsnav-ctl stats.
#include <nlohmann/json.hpp>

#include <atomic>
#include <chrono>
#include <string>

#include "http_stub.hpp"

namespace fsnav::test {

// A schema-valid answer per task; empty for a task the stub does not know.
inline std::string openai_stub_answer(const std::string& task) {
  if (task == "frontier_choice") return R"({"decision":"commit","choice":"A","reason":"stub"})";
  if (task == "verify") return R"({"is_target":true,"confidence":0.9})";
  if (task == "escape_heading") return R"({"heading_deg":90,"reason":"stub"})";
  if (task == "rescan") return R"({"found":false,"reason":"stub"})";
  if (task == "floor_change") return R"({"move":"stay"})";
  return "";
}

class OpenAiTaskStub {
 public:
  // Deliberation tasks (all but the gate's `verify`) are answered after `deliberation_delay`,
  // like a model that takes its time; the server serves one connection at a time.
  explicit OpenAiTaskStub(std::chrono::milliseconds deliberation_delay = std::chrono::milliseconds(0))
      : deliberation_delay_(deliberation_delay) {}

  std::string base_url() const { return http_.base_url(); }
  int requests() const { return http_.requests(); }
  int unanswerable() const { return unanswerable_.load(); }

 private:
  StubReply answer(const std::string& body) {
    const auto request = nlohmann::json::parse(body, nullptr, false);
    const std::string task =
        request.is_discarded() ? "" : request.value("/response_format/json_schema/name"_json_pointer, "");
    const std::string text = openai_stub_answer(task);
    if (text.empty()) {
      ++unanswerable_;
      return HttpStub::json(400, R"({"error":{"message":"the stub knows no task ')" + task + "'\"}}");
    }
    const nlohmann::json reply = {{"choices", {{{"index", 0}, {"message", {{"role", "assistant"}, {"content", text}}}}}}};
    StubReply ok = HttpStub::json(200, reply.dump());
    if (task != "verify") ok.delay = deliberation_delay_;
    return ok;
  }

  const std::chrono::milliseconds deliberation_delay_;
  std::atomic<int> unanswerable_{0};
  HttpStub http_{[this](const std::string& body) { return answer(body); }};
};

// Calls the proxy recorded on `backend` in `fsnav-ctl stats` output: the sum of its latency
// histograms (uint64 counts are JSON strings).
inline uint64_t calls_on(const nlohmann::json& stats, const std::string& backend) {
  uint64_t calls = 0;
  for (const auto& histogram : stats.value("latency", nlohmann::json::array())) {
    if (histogram.value("backend", "") != backend) continue;
    for (const auto& count : histogram.value("counts", nlohmann::json::array()))
      calls += std::stoull(count.is_string() ? count.get<std::string>() : count.dump());
  }
  return calls;
}

}  // namespace fsnav::test
