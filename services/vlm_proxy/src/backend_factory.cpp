#include "fsnav/vlm_proxy/backend_factory.hpp"

#include <filesystem>

#include "fsnav/vlm_proxy/openai_backend.hpp"
#include "fsnav/vlm_proxy/replay_backend.hpp"
#include "fsnav/vlm_proxy/sim_backend.hpp"

namespace fsnav::vlm_proxy {

std::shared_ptr<Backend> make_backend(const std::string& name, const Config& settings, const BackendDeps& deps) {
  if (name == "sim") {
    if (!deps.oracle) throw ConfigError("backend 'sim' needs the sim's oracle, and this process has none");
    return std::make_shared<SimBackend>(SimSettings::from_config(settings), deps.oracle);
  }
  if (name == "openai") return std::make_shared<OpenAiBackend>(OpenAiSettings::from_config(settings, deps.base_dir));
  if (name == "replay") {
    settings.expect_only({"log"});
    std::filesystem::path log = settings.get_string("log");
    if (log.is_relative()) log = std::filesystem::path(deps.base_dir) / log;
    return std::make_shared<ReplayBackend>(log.string());
  }
  throw ConfigError("unknown backend '" + name + "' (allowed: sim, openai, replay)");
}

}  // namespace fsnav::vlm_proxy
