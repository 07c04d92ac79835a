#include "fsnav/vlm_proxy/proxy_settings.hpp"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>

namespace fsnav::vlm_proxy {

namespace {

using vlm_client::directory_of;
using vlm_client::read_token_file;
using vlm_client::resolve_against;

// "file: key 'a.b' = value: allowed", the shape of fsnav::Config's own errors.
[[noreturn]] void fail(const Config& c, const std::string& key, const std::string& value, const std::string& allowed) {
  const std::string path = c.prefix().empty() ? key : c.prefix() + "." + key;
  throw ConfigError(c.source() + ": key '" + path + "' = '" + value + "': " + allowed);
}

BudgetLimits read_limits(const Config& c) {
  c.expect_only({"deliberation_calls", "deliberation_image_calls", "gate_calls", "floor_calls", "decision_limit_s",
                 "max_tracked_runs"});
  BudgetLimits l;
  l.deliberation_calls = static_cast<uint32_t>(c.get_int("deliberation_calls", 0, 1000));
  l.deliberation_image_calls = static_cast<uint32_t>(c.get_int("deliberation_image_calls", 0, l.deliberation_calls));
  l.gate_calls = static_cast<uint32_t>(c.get_int("gate_calls", 0, 1000000000));
  l.floor_calls = static_cast<uint32_t>(c.get_int("floor_calls", 0, 1000));
  l.decision_limit_s = c.get_double("decision_limit_s", 1.0, 3600.0);
  l.max_tracked_runs = static_cast<size_t>(c.get_int("max_tracked_runs", 1, 1000000, 4096));
  return l;
}

}  // namespace

ProxySettings ProxySettings::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the proxy configuration");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return parse(text, path, directory_of(path));
}

ProxySettings ProxySettings::parse(const std::string& text, const std::string& source_name,
                                   const std::string& base_dir) {
  auto config = std::make_shared<const Config>(Config::parse(text, source_name));
  const Config& c = *config;
  c.expect_only({"listen", "admin_token_file", "backend", "budgets", "breaker", "latency_buckets_s",
                 "default_deadline_s", "record_path", "backends"});
  ProxySettings s;
  s.source = source_name;
  s.base_dir = base_dir;
  s.config = config;
  const auto endpoint = vlm_client::ProxyEndpoint::from_config(c, base_dir);
  s.listen = endpoint.listen;
  s.admin_token_file = endpoint.admin_token_file;
  s.backend = c.get_one_of("backend", kBackendNames);
  s.limits = read_limits(c.section("budgets"));
  const Config breaker = c.section("breaker");
  breaker.expect_only({"failure_threshold", "cooldown_s"});
  s.breaker.failure_threshold = static_cast<int>(breaker.get_int("failure_threshold", 1, 100));
  s.breaker.cooldown_s = breaker.get_double("cooldown_s", 0.0, 3600.0);
  s.latency_bounds_s = c.get_double_list("latency_buckets_s", 0.0, 3600.0);
  for (size_t i = 1; i < s.latency_bounds_s.size(); ++i) {
    if (s.latency_bounds_s[i] <= s.latency_bounds_s[i - 1]) {
      fail(c, "latency_buckets_s", std::to_string(s.latency_bounds_s[i]), "expected strictly increasing bounds");
    }
  }
  s.default_deadline_s = c.get_double("default_deadline_s", 0.1, 3600.0, s.default_deadline_s);
  s.record_path = resolve_against(base_dir, c.get_string("record_path", ""));
  c.section("backends").expect_only(kBackendNames);
  // The configured backend must be loadable now, not at the first swap.
  s.backend_settings(s.backend);
  return s;
}

Config ProxySettings::backend_settings(const std::string& name) const {
  const Config section = config->section("backends").section(name);
  if (section.has("config_file")) return Config::load(resolve(section.get_string("config_file")));
  return section;
}

std::string ProxySettings::resolve(const std::string& path) const { return resolve_against(base_dir, path); }

SimSettings SimSettings::from_config(const Config& c) {
  c.expect_only({"seed", "latency", "faults", "accuracy", "view", "oracle_timeout_s", "affinity"});
  SimSettings s;
  s.seed = static_cast<uint64_t>(c.get_int("seed", 0, 1LL << 62));
  const Config latency = c.section("latency");
  latency.expect_only({"text_call_s", "per_image_s", "jitter_s", "sleep"});
  s.text_call_s = latency.get_double("text_call_s", 0.0, 600.0);
  s.per_image_s = latency.get_double("per_image_s", 0.0, 600.0);
  s.jitter_s = latency.get_double("jitter_s", 0.0, 60.0);
  s.sleep_modelled_latency = latency.get_bool("sleep", false);
  const Config faults = c.section("faults");
  faults.expect_only({"error_rate", "timeout_rate", "timeout_s", "malformed_rate", "fence_rate"});
  s.error_rate = faults.get_double("error_rate", 0.0, 1.0);
  s.timeout_rate = faults.get_double("timeout_rate", 0.0, 1.0 - s.error_rate);
  s.timeout_s = faults.get_double("timeout_s", 0.0, 3600.0);
  s.malformed_rate = faults.get_double("malformed_rate", 0.0, 1.0);
  s.fence_rate = faults.get_double("fence_rate", 0.0, 1.0);
  const Config accuracy = c.section("accuracy");
  accuracy.expect_only({"text", "image", "dilution_per_image", "min", "verify_text", "rescan_false_alarm"});
  s.text_accuracy = accuracy.get_double("text", 0.0, 1.0);
  s.image_accuracy = accuracy.get_double("image", 0.0, 1.0);
  s.dilution_per_image = accuracy.get_double("dilution_per_image", 0.0, 1.0);
  s.min_accuracy = accuracy.get_double("min", 0.0, 1.0);
  s.verify_text_accuracy = accuracy.get_double("verify_text", 0.0, 1.0);
  s.rescan_false_alarm = accuracy.get_double("rescan_false_alarm", 0.0, 1.0);
  const Config view = c.section("view");
  view.expect_only({"range_m", "hfov_deg"});
  s.view_range_m = view.get_double("range_m", 0.1, 100.0);
  s.view_hfov_deg = view.get_double("hfov_deg", 1.0, 360.0);
  s.oracle_timeout_s = c.get_double("oracle_timeout_s", 0.01, 60.0);
  const Config affinity = c.section("affinity");
  for (const auto& goal : affinity.keys()) s.affinity[goal] = affinity.get_string_list(goal);
  return s;
}

OpenAiSettings OpenAiSettings::from_config(const Config& c, const std::string& base_dir) {
  c.expect_only({"base_url", "model", "api_key_file", "api_key_env", "request_timeout_s", "connect_timeout_s",
                 "retry_after_cap_s", "max_attempts", "temperature", "max_tokens", "json_schema"});
  OpenAiSettings s;
  s.base_url = c.get_string("base_url");
  if (s.base_url.rfind("http://", 0) != 0 && s.base_url.rfind("https://", 0) != 0) {
    fail(c, "base_url", s.base_url, "expected an http:// or https:// URL such as http://127.0.0.1:8000/v1");
  }
  while (!s.base_url.empty() && s.base_url.back() == '/') s.base_url.pop_back();
  s.model = c.get_string("model");
  const std::string key_file = c.get_string("api_key_file", "");
  const std::string key_env = c.get_string("api_key_env", "");
  if (!key_file.empty()) {
    s.api_key = read_token_file(resolve_against(base_dir, key_file));
  } else if (!key_env.empty()) {
    const char* value = std::getenv(key_env.c_str());
    if (!value || !*value) fail(c, "api_key_env", key_env, "expected the name of a variable set in the environment");
    s.api_key = value;
  }
  s.request_timeout_s = c.get_double("request_timeout_s", 0.1, 3600.0, s.request_timeout_s);
  s.connect_timeout_s = c.get_double("connect_timeout_s", 0.01, 60.0, s.connect_timeout_s);
  s.retry_after_cap_s = c.get_double("retry_after_cap_s", 0.0, 60.0, s.retry_after_cap_s);
  s.max_attempts = static_cast<int>(c.get_int("max_attempts", 1, 10, s.max_attempts));
  s.temperature = c.get_double("temperature", 0.0, 2.0, s.temperature);
  s.default_max_tokens = static_cast<int>(c.get_int("max_tokens", 1, 32768, s.default_max_tokens));
  s.json_schema = c.get_bool("json_schema", s.json_schema);
  return s;
}

}  // namespace fsnav::vlm_proxy

namespace fsnav::vlm_proxy {

bool ensure_token_file(const std::string& path) {
  if (std::filesystem::exists(path)) return false;
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent);
  std::random_device entropy;
  std::string token;
  static constexpr char hex[] = "0123456789abcdef";
  for (int i = 0; i < 32; ++i) token += hex[entropy() % 16];
  {
    std::ofstream out(path);
    if (!out) throw ConfigError("token file '" + path + "' cannot be created (expected a writable path)");
    out << token << '\n';
  }
  std::filesystem::permissions(path, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write,
                               std::filesystem::perm_options::replace);
  return true;
}

}  // namespace fsnav::vlm_proxy
