#pragma once
// A scripted backend for proxy tests: answers with fixed text, status and latency.
#include <atomic>
#include <thread>

#include "fsnav/vlm_proxy/backend.hpp"

namespace fsnav::test {

class FakeBackend final : public vlm_proxy::Backend {
 public:
  explicit FakeBackend(std::string name, std::string text = R"({"is_target": true, "confidence": 0.9})")
      : name_(std::move(name)), text_(std::move(text)) {}

  const std::string& name() const override { return name_; }
  vlm_proxy::BackendResult complete(const vlm::CompleteRequest&, const vlm_proxy::CallContext& context) override {
    ++calls;
    if (hold.count() > 0) std::this_thread::sleep_for(hold);
    if (wait_for_cancel) {
      // Like a hung model server: only the client's cancellation (or 10 s) ends it.
      const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(10);
      while (!context.is_cancelled() && std::chrono::steady_clock::now() < give_up) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      saw_cancel = context.is_cancelled();
      return {vlm_proxy::BackendStatus::Cancelled, "", 0.0, "cancelled"};
    }
    last_seconds_left = context.seconds_left();
    return {status.load(), text_, latency_s.load(), status == vlm_proxy::BackendStatus::Ok ? "" : "scripted failure"};
  }

  std::atomic<vlm_proxy::BackendStatus> status{vlm_proxy::BackendStatus::Ok};
  std::atomic<double> latency_s{1.0};
  std::atomic<int> calls{0};
  std::chrono::milliseconds hold{0};
  bool wait_for_cancel = false;
  std::atomic<bool> saw_cancel{false};
  double last_seconds_left = 0.0;

 private:
  std::string name_;
  std::string text_;
};

inline vlm::CompleteRequest request(vlm::Purpose purpose, vlm::Task task, bool with_image,
                                    const std::string& run = "run", const std::string& decision = "d1") {
  vlm::CompleteRequest r;
  r.set_run_id(run);
  r.set_decision_id(decision);
  r.set_purpose(purpose);
  r.set_task(task);
  r.add_parts()->set_text("question");
  if (with_image) r.add_parts()->mutable_image()->set_jpeg(std::string("\xff\xd8\xff\xd9", 4));
  return r;
}

inline vlm_proxy::CallContext seconds(double s) {
  return {std::chrono::steady_clock::now() +
              std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(s)),
          {}};
}

}  // namespace fsnav::test
