#include "fsnav/vlm_proxy/replay_backend.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "fsnav/vlm_reply/schemas.hpp"

namespace fsnav::vlm_proxy {

ReplayBackend::ReplayBackend(const std::string& log_path) {
  std::ifstream in(log_path);
  if (!in) throw std::runtime_error("replay log " + log_path + ": cannot open");
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto record = nlohmann::json::parse(line, nullptr, false);
    auto fail = [&](const std::string& what) {
      throw std::runtime_error("replay log " + log_path + ":" + std::to_string(number) + ": " + what);
    };
    if (!record.is_object()) fail("not a JSON object");
    for (const char* key : {"run_id", "decision_id", "task", "text"}) {
      if (!record.contains(key) || !record[key].is_string()) fail(std::string("\"") + key + "\" must be a string");
    }
    const double latency = record.value("latency_s", 0.0);
    replies_[{record["run_id"], record["decision_id"], record["task"]}].push_back({record["text"], latency});
  }
}

BackendResult ReplayBackend::complete(const vlm::CompleteRequest& request, const CallContext&) {
  const Key key{request.run_id(), request.decision_id(), std::string(vlm_reply::task_name(request.task()))};
  std::lock_guard lock(mutex_);
  auto found = replies_.find(key);
  if (found == replies_.end() || found->second.empty()) {
    return {BackendStatus::Error, "", 0.0,
            "no recorded reply for run " + request.run_id() + ", decision " + request.decision_id() + ", task " +
                std::get<2>(key)};
  }
  Recorded next = std::move(found->second.front());
  found->second.pop_front();
  return {BackendStatus::Ok, std::move(next.text), next.latency_s, ""};
}

size_t ReplayBackend::remaining() const {
  std::lock_guard lock(mutex_);
  size_t n = 0;
  for (const auto& [key, queue] : replies_) n += queue.size();
  return n;
}

void CallRecorder::record(const vlm::CompleteRequest& request, const BackendResult& result) {
  if (result.status != BackendStatus::Ok) return;  // replay reproduces answers, not outages
  const nlohmann::json line = {{"run_id", request.run_id()},
                               {"decision_id", request.decision_id()},
                               {"task", std::string(vlm_reply::task_name(request.task()))},
                               {"text", result.text},
                               {"latency_s", result.latency_s}};
  std::lock_guard lock(mutex_);
  std::ofstream out(path_, std::ios::app);
  out << line.dump() << '\n';
}

}  // namespace fsnav::vlm_proxy
