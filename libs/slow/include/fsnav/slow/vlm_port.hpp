#pragma once
// The real ModelPort: the vlm_proxy's gRPC client (gRPC itself stays inside fsnav_vlm_client).
#include <string>

#include "fsnav/slow/ports.hpp"
#include "fsnav/vlm_client/client.hpp"

namespace fsnav::slow {

class VlmProxyPort : public ModelPort {
 public:
  explicit VlmProxyPort(const std::string& address) : client_(address) {}
  vlm::CompleteReply complete(const vlm::CompleteRequest& request, SteadyTime deadline) override {
    return client_.complete(request, deadline);
  }

 private:
  vlm_client::VlmClient client_;
};

}  // namespace fsnav::slow
