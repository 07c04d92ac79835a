#pragma once
// Clients of the proxy for the verification gate, the deliberator and fsnav-ctl.
// Neither throws nor blocks past the deadline it is given; gRPC stays in client.cpp.
#include <chrono>
#include <memory>
#include <string>

#include "fsnav/common/expected.hpp"
#include "vlm.pb.h"

namespace fsnav::vlm_client {

class VlmClient {
 public:
  explicit VlmClient(const std::string& address);  // host:port
  ~VlmClient();
  VlmClient(const VlmClient&) = delete;
  VlmClient& operator=(const VlmClient&) = delete;

  // The proxy's reply; a transport failure becomes REFUSAL_TIMEOUT (deadline passed)
  // or REFUSAL_BACKEND_ERROR (anything else), with the gRPC message.
  vlm::CompleteReply complete(const vlm::CompleteRequest& request, std::chrono::steady_clock::time_point deadline);
  Expected<vlm::Counters, std::string> run_counters(const std::string& run_id,
                                               std::chrono::steady_clock::time_point deadline);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class VlmAdminClient {
 public:
  VlmAdminClient(const std::string& address, std::string token);
  ~VlmAdminClient();
  VlmAdminClient(const VlmAdminClient&) = delete;
  VlmAdminClient& operator=(const VlmAdminClient&) = delete;

  Expected<vlm::StatsReply, std::string> stats(std::chrono::steady_clock::time_point deadline);
  Expected<vlm::AdminReply, std::string> set_backend(const std::string& backend, const std::string& config_path,
                                                std::chrono::steady_clock::time_point deadline);
  Expected<vlm::AdminReply, std::string> reload(std::chrono::steady_clock::time_point deadline);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fsnav::vlm_client
