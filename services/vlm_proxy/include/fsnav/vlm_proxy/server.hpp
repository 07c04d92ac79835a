#pragma once
// The gRPC face of the proxy: services Vlm and VlmAdmin of idl/vlm.proto plus
// grpc.health.v1. gRPC headers stay in server.cpp.
#include <memory>
#include <string>

#include "fsnav/vlm_proxy/admin.hpp"
#include "fsnav/vlm_proxy/proxy.hpp"

namespace fsnav::vlm_proxy {

class VlmServer {
 public:
  // Listens on `listen` (host:port; port 0 picks a free one). Throws std::runtime_error
  // when the address cannot be bound.
  VlmServer(VlmProxy& proxy, ProxyAdmin& admin, const std::string& listen, double default_deadline_s);
  ~VlmServer();
  VlmServer(const VlmServer&) = delete;
  VlmServer& operator=(const VlmServer&) = delete;

  int port() const;
  // Stops accepting calls and waits for in-flight ones (bounded by their deadlines).
  void shutdown();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fsnav::vlm_proxy
