#include "fsnav/vlm_client/client.hpp"

#include <grpcpp/grpcpp.h>

#include <mutex>

#include "vlm.grpc.pb.h"

namespace fsnav::vlm_client {

namespace {

std::chrono::system_clock::time_point system_deadline(std::chrono::steady_clock::time_point deadline) {
  return std::chrono::system_clock::now() +
         std::chrono::duration_cast<std::chrono::system_clock::duration>(deadline - std::chrono::steady_clock::now());
}

std::string describe(const grpc::Status& status) {
  return "gRPC " + std::to_string(static_cast<int>(status.error_code())) + ": " + status.error_message();
}

template <class Reply, class Call>
Expected<Reply, std::string> unary(std::chrono::steady_clock::time_point deadline, Call&& call) {
  grpc::ClientContext context;
  context.set_deadline(system_deadline(deadline));
  Reply reply;
  const grpc::Status status = call(&context, &reply);
  if (!status.ok()) return unexpected(describe(status));
  return reply;
}

}  // namespace

// A channel that failed to connect stays in TRANSIENT_FAILURE until gRPC's backoff (up to
// 120 s) lets it retry, failing every call at once meanwhile: a proxy restarted after a crash
// stayed unreachable long after it was back. Such a channel is replaced before a call; a fresh
// one connects at once, and fails at once while the proxy is down, so fail-open stays fast.
struct VlmClient::Impl {
  std::string address;
  std::mutex mutex;
  std::shared_ptr<grpc::Channel> channel;
  std::shared_ptr<vlm::Vlm::Stub> stub;  // shared: a replacement never pulls it from under a call

  explicit Impl(std::string to) : address(std::move(to)) { connect(); }
  void connect() {
    channel = grpc::CreateChannel(address, grpc::InsecureChannelCredentials());
    stub = vlm::Vlm::NewStub(channel);
  }
  std::shared_ptr<vlm::Vlm::Stub> usable_stub() {
    std::lock_guard lock(mutex);
    if (channel->GetState(false) == GRPC_CHANNEL_TRANSIENT_FAILURE) connect();
    return stub;
  }
};

VlmClient::VlmClient(const std::string& address) : impl_(std::make_unique<Impl>(address)) {}

VlmClient::~VlmClient() = default;

vlm::CompleteReply VlmClient::complete(const vlm::CompleteRequest& request, std::chrono::steady_clock::time_point deadline) {
  grpc::ClientContext context;
  context.set_deadline(system_deadline(deadline));
  vlm::CompleteReply reply;
  const grpc::Status status = impl_->usable_stub()->Complete(&context, request, &reply);
  if (status.ok()) return reply;
  vlm::CompleteReply failed;
  failed.set_refusal(status.error_code() == grpc::StatusCode::DEADLINE_EXCEEDED ? vlm::REFUSAL_TIMEOUT
                                                                                 : vlm::REFUSAL_BACKEND_ERROR);
  failed.set_message("vlm_proxy unreachable or failed: " + describe(status));
  return failed;
}

Expected<vlm::Counters, std::string> VlmClient::run_counters(const std::string& run_id,
                                                        std::chrono::steady_clock::time_point deadline) {
  vlm::RunRequest request;
  request.set_run_id(run_id);
  return unary<vlm::Counters>(deadline, [&](grpc::ClientContext* c, vlm::Counters* r) {
    return impl_->usable_stub()->RunCounters(c, request, r);
  });
}

struct VlmAdminClient::Impl {
  std::unique_ptr<vlm::VlmAdmin::Stub> stub;
  std::string token;
};

VlmAdminClient::VlmAdminClient(const std::string& address, std::string token)
    : impl_(std::make_unique<Impl>(
          Impl{vlm::VlmAdmin::NewStub(grpc::CreateChannel(address, grpc::InsecureChannelCredentials())), std::move(token)})) {}

VlmAdminClient::~VlmAdminClient() = default;

Expected<vlm::StatsReply, std::string> VlmAdminClient::stats(std::chrono::steady_clock::time_point deadline) {
  vlm::StatsRequest request;
  request.set_token(impl_->token);
  return unary<vlm::StatsReply>(deadline, [&](grpc::ClientContext* c, vlm::StatsReply* r) {
    return impl_->stub->Stats(c, request, r);
  });
}

Expected<vlm::AdminReply, std::string> VlmAdminClient::set_backend(const std::string& backend,
                                                              const std::string& config_path,
                                                              std::chrono::steady_clock::time_point deadline) {
  vlm::SetBackendRequest request;
  request.set_token(impl_->token);
  request.set_backend(backend);
  request.set_config_path(config_path);
  return unary<vlm::AdminReply>(deadline, [&](grpc::ClientContext* c, vlm::AdminReply* r) {
    return impl_->stub->SetBackend(c, request, r);
  });
}

Expected<vlm::AdminReply, std::string> VlmAdminClient::reload(std::chrono::steady_clock::time_point deadline) {
  vlm::ReloadRequest request;
  request.set_token(impl_->token);
  return unary<vlm::AdminReply>(deadline, [&](grpc::ClientContext* c, vlm::AdminReply* r) {
    return impl_->stub->Reload(c, request, r);
  });
}

}  // namespace fsnav::vlm_client
