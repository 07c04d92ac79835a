#pragma once
// Replays recorded model replies for regression tests. The log is JSON Lines, one call a
// line, as the proxy's recorder writes it:
//   {"run_id": "...", "decision_id": "...", "task": "verify", "text": "...", "latency_s": 2.1}
// A request is answered by the next unused line with the same run id, decision id and
// task; when none is left the call fails with a message naming the key.
#include <deque>
#include <map>
#include <mutex>
#include <string>
#include <tuple>

#include "fsnav/vlm_proxy/backend.hpp"

namespace fsnav::vlm_proxy {

class ReplayBackend final : public Backend {
 public:
  // Throws std::runtime_error naming the file and line of a malformed record.
  explicit ReplayBackend(const std::string& log_path);
  const std::string& name() const override { return name_; }
  BackendResult complete(const vlm::CompleteRequest& request, const CallContext& context) override;
  size_t remaining() const;

 private:
  struct Recorded {
    std::string text;
    double latency_s;
  };
  using Key = std::tuple<std::string, std::string, std::string>;
  std::string name_ = "replay";
  mutable std::mutex mutex_;
  std::map<Key, std::deque<Recorded>> replies_;
};

// Appends one line per completed call in the format ReplayBackend reads.
class CallRecorder {
 public:
  explicit CallRecorder(std::string path) : path_(std::move(path)) {}
  void record(const vlm::CompleteRequest& request, const BackendResult& result);

 private:
  std::string path_;
  std::mutex mutex_;
};

}  // namespace fsnav::vlm_proxy
