#include "fsnav/episode_log/log_dir.hpp"

#include <filesystem>
#include <system_error>

namespace fsnav::episode_log {

EpisodeLogConfig load_episode_log_config(const Config& c) {
  c.expect_only({"dir"});
  EpisodeLogConfig e;
  e.dir = c.get_string("dir");
  return e;
}

std::string prepare_episode_log_dir(const Config& config, const EpisodeLogConfig& episode_log,
                                    const std::optional<std::string>& override_dir,
                                    const std::string& service_log_dir) {
  namespace fs = std::filesystem;
  fs::path dir;
  std::string origin;
  if (override_dir) {
    dir = *override_dir;
    origin = "flag --episode-log-dir '" + *override_dir + "'";
  } else {
    dir = episode_log.dir;
    origin = config.source() + ": key 'episode_log.dir' = '" + episode_log.dir + "'";
    if (dir.is_relative() && !dir.empty()) dir = service_log_dir.empty() ? fs::path() : fs::path(service_log_dir) / dir;
  }
  if (dir.empty()) return "";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) {
    throw ConfigError(origin + ": cannot create the directory " + dir.string() + " (" +
                      (ec ? ec.message() : std::string("not a directory")) + ")");
  }
  return dir.string();
}

}  // namespace fsnav::episode_log
