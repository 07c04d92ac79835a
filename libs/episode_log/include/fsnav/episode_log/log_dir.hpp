#pragma once
// Where the episode logs go: the `episode_log` section of a service's config (the reactive base
// writes each episode's log there, memory_store its 3-D map beside it) and the --episode-log-dir
// flag, resolved the same way for both.
#include <optional>
#include <string>

#include "fsnav/common/config.hpp"

namespace fsnav::episode_log {

struct EpisodeLogConfig {
  std::string dir;  // empty: off; relative: under the service's --log-dir (off without one)
};

// The section `episode_log` ({dir}).
EpisodeLogConfig load_episode_log_config(const Config& section);

// The directory episode logs go to, created if needed; empty when logging is off.
// `override_dir` (the --episode-log-dir flag, relative to the working directory) wins over
// `episode_log.dir`; `service_log_dir` is the service's --log-dir. Throws ConfigError naming
// the key (or flag) and the value when the directory cannot be created.
std::string prepare_episode_log_dir(const Config& config, const EpisodeLogConfig& episode_log,
                                    const std::optional<std::string>& override_dir,
                                    const std::string& service_log_dir);

}  // namespace fsnav::episode_log
