#pragma once
// config/vlm_proxy.yaml, validated at start (a wrong value stops the process naming the
// key, the value and what is allowed). Relative paths resolve against the file's folder.
#include <memory>
#include <string>
#include <vector>

#include "fsnav/common/config.hpp"
#include "fsnav/vlm_proxy/budget.hpp"
#include "fsnav/vlm_proxy/circuit_breaker.hpp"
#include "fsnav/vlm_proxy/openai_backend.hpp"
#include "fsnav/vlm_proxy/sim_backend.hpp"
#include "fsnav/vlm_client/endpoint.hpp"

namespace fsnav::vlm_proxy {

inline const std::vector<std::string> kBackendNames{"sim", "openai", "replay"};

struct ProxySettings {
  std::string source;    // the file it came from
  std::string base_dir;  // where relative paths start
  std::string listen = vlm_client::ProxyEndpoint().listen;  // the endpoint clients read (endpoint.hpp)
  std::string admin_token_file;
  std::string backend;
  BudgetLimits limits;
  BreakerSettings breaker;
  std::vector<double> latency_bounds_s;
  double default_deadline_s = 120.0;  // for clients that send no deadline
  std::string record_path;            // empty: no recording
  std::shared_ptr<const Config> config;

  // Throws ConfigError.
  static ProxySettings load(const std::string& path);
  static ProxySettings parse(const std::string& text, const std::string& source_name, const std::string& base_dir);

  // The settings of a backend: `backends.<name>`, or the file its `config_file` names.
  Config backend_settings(const std::string& name) const;
  std::string resolve(const std::string& path) const;
};

}  // namespace fsnav::vlm_proxy

namespace fsnav::vlm_proxy {
// Creates the token file with a fresh random token (mode 0600) when it does not exist,
// so a first start works without a manual step; true when it created one.
bool ensure_token_file(const std::string& path);
}  // namespace fsnav::vlm_proxy
