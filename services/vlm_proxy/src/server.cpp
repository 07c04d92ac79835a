#include "fsnav/vlm_proxy/server.hpp"

#include <grpcpp/grpcpp.h>
#include <grpcpp/health_check_service_interface.h>
#include <spdlog/spdlog.h>

#include <stdexcept>

#include "vlm.grpc.pb.h"

namespace fsnav::vlm_proxy {

namespace {

// gRPC deadlines are system_clock; the proxy works on steady_clock.
SteadyTime steady_deadline(const grpc::ServerContext& context, double default_deadline_s) {
  const auto deadline = context.deadline();
  const auto now = std::chrono::system_clock::now();
  const auto fallback = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(default_deadline_s));
  // An absent deadline is system_clock::time_point::max().
  if (deadline - now > fallback) return std::chrono::steady_clock::now() + fallback;
  return std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(deadline - now);
}

class VlmService final : public vlm::Vlm::Service {
 public:
  VlmService(VlmProxy& proxy, double default_deadline_s) : proxy_(proxy), default_deadline_s_(default_deadline_s) {}

  grpc::Status Complete(grpc::ServerContext* context, const vlm::CompleteRequest* request, vlm::CompleteReply* reply) override {
    CallContext call{steady_deadline(*context, default_deadline_s_), [context] { return context->IsCancelled(); }};
    *reply = proxy_.complete(*request, call);
    return grpc::Status::OK;
  }

  grpc::Status RunCounters(grpc::ServerContext*, const vlm::RunRequest* request, vlm::Counters* reply) override {
    *reply = proxy_.run_counters(request->run_id());
    return grpc::Status::OK;
  }

 private:
  VlmProxy& proxy_;
  double default_deadline_s_;
};

class AdminService final : public vlm::VlmAdmin::Service {
 public:
  AdminService(VlmProxy& proxy, ProxyAdmin& admin) : proxy_(proxy), admin_(admin) {}

  grpc::Status Stats(grpc::ServerContext*, const vlm::StatsRequest* request, vlm::StatsReply* reply) override {
    if (!admin_.token_ok(request->token())) return denied("Stats");
    *reply = proxy_.stats();
    return grpc::Status::OK;
  }

  grpc::Status SetBackend(grpc::ServerContext*, const vlm::SetBackendRequest* request, vlm::AdminReply* reply) override {
    if (!admin_.token_ok(request->token())) return denied("SetBackend");
    fill(admin_.set_backend(request->backend(), request->config_path()), *reply);
    return grpc::Status::OK;
  }

  grpc::Status Reload(grpc::ServerContext*, const vlm::ReloadRequest* request, vlm::AdminReply* reply) override {
    if (!admin_.token_ok(request->token())) return denied("Reload");
    fill(admin_.reload(), *reply);
    return grpc::Status::OK;
  }

 private:
  static grpc::Status denied(const char* rpc) {
    spdlog::warn("admin {} refused: wrong token", rpc);
    return {grpc::StatusCode::PERMISSION_DENIED, "wrong admin token"};
  }
  static void fill(const AdminOutcome& outcome, vlm::AdminReply& reply) {
    reply.set_ok(outcome.ok);
    reply.set_message(outcome.message);
    reply.set_backend(outcome.backend);
  }

  VlmProxy& proxy_;
  ProxyAdmin& admin_;
};

}  // namespace

struct VlmServer::Impl {
  Impl(VlmProxy& proxy, ProxyAdmin& admin, double default_deadline_s)
      : vlm(proxy, default_deadline_s), admin_service(proxy, admin) {}
  VlmService vlm;
  AdminService admin_service;
  std::unique_ptr<grpc::Server> server;
  int port = 0;
};

VlmServer::VlmServer(VlmProxy& proxy, ProxyAdmin& admin, const std::string& listen, double default_deadline_s)
    : impl_(std::make_unique<Impl>(proxy, admin, default_deadline_s)) {
  grpc::EnableDefaultHealthCheckService(true);
  grpc::ServerBuilder builder;
  // gRPC sets SO_REUSEPORT by default: a second stack's proxy on the same port would then
  // share it silently, and the kernel would hand each client to either proxy (the wrong
  // stack's budgets and oracle). One proxy per port: a taken port fails the start.
  builder.AddChannelArgument(GRPC_ARG_ALLOW_REUSEPORT, 0);
  builder.AddListeningPort(listen, grpc::InsecureServerCredentials(), &impl_->port);
  builder.RegisterService(&impl_->vlm);
  builder.RegisterService(&impl_->admin_service);
  impl_->server = builder.BuildAndStart();
  if (!impl_->server || impl_->port == 0)
    throw std::runtime_error("cannot listen on " + listen + " (is another vlm_proxy using the port?)");
  spdlog::info("serving fsnav.vlm.Vlm and VlmAdmin on {} (port {})", listen, impl_->port);
}

VlmServer::~VlmServer() { shutdown(); }

int VlmServer::port() const { return impl_->port; }

void VlmServer::shutdown() {
  if (impl_->server) {
    impl_->server->Shutdown(std::chrono::system_clock::now() + std::chrono::seconds(5));
    impl_->server->Wait();
    impl_->server.reset();
  }
}

}  // namespace fsnav::vlm_proxy
