#include "fsnav/vlm_client/endpoint.hpp"

#include <filesystem>
#include <fstream>

namespace fsnav::vlm_client {

namespace {

std::string trim(const std::string& text) {
  const size_t begin = text.find_first_not_of(" \t\r\n");
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(" \t\r\n") - begin + 1);
}

}  // namespace

ProxyEndpoint ProxyEndpoint::load(const std::string& path) { return from_config(Config::load(path), directory_of(path)); }

ProxyEndpoint ProxyEndpoint::from_config(const Config& c, const std::string& base_dir) {
  ProxyEndpoint e;
  e.listen = c.get_string("listen", e.listen);
  if (e.listen.find(':') == std::string::npos) {
    // "file: key 'a.b' = value: allowed", the shape of fsnav::Config's own errors.
    const std::string key = c.prefix().empty() ? "listen" : c.prefix() + ".listen";
    throw ConfigError(c.source() + ": key '" + key + "' = '" + e.listen + "': expected host:port, e.g. 127.0.0.1:50051");
  }
  e.admin_token_file = resolve_against(base_dir, c.get_string("admin_token_file"));
  return e;
}

std::string directory_of(const std::string& path) {
  const auto parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? "." : parent.string();
}

std::string resolve_against(const std::string& base_dir, const std::string& path) {
  if (path.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(base_dir) / path).string();
}

std::string read_token_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("token file '" + path + "' cannot be read (expected a readable file holding a token)");
  std::string line;
  std::getline(in, line);
  const std::string token = trim(line);
  if (token.empty()) throw ConfigError("token file '" + path + "' is empty (expected a file holding a token)");
  return token;
}

}  // namespace fsnav::vlm_client
