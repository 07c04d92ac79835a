#pragma once
// Operator actions on a running proxy: SetBackend (by name, optionally from a settings
// file) and Reload (re-read vlm_proxy.yaml and switch to the backend it names). Budgets
// are fixed for the process's life: no admin action can lift them mid-run.
#include <string>

#include "fsnav/vlm_proxy/backend_factory.hpp"
#include "fsnav/vlm_proxy/proxy.hpp"
#include "fsnav/vlm_proxy/proxy_settings.hpp"

namespace fsnav::vlm_proxy {

struct AdminOutcome {
  bool ok = false;
  std::string message;
  std::string backend;  // the backend in use afterwards
};

class ProxyAdmin {
 public:
  ProxyAdmin(VlmProxy& proxy, ProxySettings settings, BackendDeps deps);

  // Builds the backend first; only a backend that loaded is swapped in.
  AdminOutcome set_backend(const std::string& name, const std::string& settings_file);
  AdminOutcome reload();
  // Constant-time comparison with the token read at start (or at the last reload).
  bool token_ok(const std::string& token) const;

 private:
  VlmProxy& proxy_;
  ProxySettings settings_;
  BackendDeps deps_;
  std::string token_;
  mutable std::mutex mutex_;
};

}  // namespace fsnav::vlm_proxy
