#include "fsnav/vlm_proxy/admin.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

namespace fsnav::vlm_proxy {

ProxyAdmin::ProxyAdmin(VlmProxy& proxy, ProxySettings settings, BackendDeps deps)
    : proxy_(proxy), settings_(std::move(settings)), deps_(std::move(deps)),
      token_(vlm_client::read_token_file(settings_.admin_token_file)) {}

AdminOutcome ProxyAdmin::set_backend(const std::string& name, const std::string& settings_file) {
  std::lock_guard lock(mutex_);
  try {
    if (std::find(kBackendNames.begin(), kBackendNames.end(), name) == kBackendNames.end()) {
      throw ConfigError("unknown backend '" + name + "' (allowed: sim, openai, replay)");
    }
    const Config settings = settings_file.empty() ? settings_.backend_settings(name) : Config::load(settings_file);
    auto backend = make_backend(name, settings, deps_);
    const std::string previous = proxy_.swap(std::move(backend));
    return {true, "switched from " + previous + " to " + name, name};
  } catch (const std::exception& e) {
    spdlog::warn("set-backend {} failed, keeping {}: {}", name, proxy_.backend_name(), e.what());
    return {false, e.what(), proxy_.backend_name()};
  }
}

AdminOutcome ProxyAdmin::reload() {
  std::lock_guard lock(mutex_);
  try {
    ProxySettings fresh = ProxySettings::load(settings_.source);
    std::string token = vlm_client::read_token_file(fresh.admin_token_file);
    auto backend = make_backend(fresh.backend, fresh.backend_settings(fresh.backend), deps_);
    const std::string previous = proxy_.swap(std::move(backend));
    settings_ = std::move(fresh);
    token_ = std::move(token);
    spdlog::info("reloaded {} (budgets, breaker and listen address keep their start values)", settings_.source);
    return {true, "reloaded; switched from " + previous + " to " + settings_.backend, settings_.backend};
  } catch (const std::exception& e) {
    spdlog::warn("reload of {} failed, keeping {}: {}", settings_.source, proxy_.backend_name(), e.what());
    return {false, e.what(), proxy_.backend_name()};
  }
}

bool ProxyAdmin::token_ok(const std::string& token) const {
  std::lock_guard lock(mutex_);
  if (token.size() != token_.size()) return false;
  unsigned char diff = 0;
  for (size_t i = 0; i < token.size(); ++i) diff |= static_cast<unsigned char>(token[i] ^ token_[i]);
  return diff == 0;
}

}  // namespace fsnav::vlm_proxy
