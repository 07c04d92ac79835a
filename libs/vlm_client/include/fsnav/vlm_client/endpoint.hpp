#pragma once
// Where a client finds the stack's vlm_proxy: the `listen` address and the admin token file
// of config/vlm_proxy.yaml, read without the proxy's own settings (budgets, backends), so
// that fsnav-ctl needs neither the proxy nor its backends to reach it.
#include <string>

#include "fsnav/common/config.hpp"

namespace fsnav::vlm_client {

struct ProxyEndpoint {
  std::string listen = "127.0.0.1:50051";  // host:port
  std::string admin_token_file;            // resolved against the file's folder

  // Throws ConfigError. Only these two keys are read; the rest of the file is the proxy's.
  static ProxyEndpoint load(const std::string& path);
  static ProxyEndpoint from_config(const Config& c, const std::string& base_dir);
};

// The folder a configuration file's relative paths start at ("." for a bare file name).
std::string directory_of(const std::string& path);
// `path` as given, when empty or absolute; else `base_dir`/`path`.
std::string resolve_against(const std::string& base_dir, const std::string& path);

// Reads a token (first line, trimmed); throws ConfigError when missing or empty.
std::string read_token_file(const std::string& path);

}  // namespace fsnav::vlm_client
