#include "fsnav/eval/eval_config.hpp"

#include <filesystem>

namespace fsnav::eval {

namespace {

std::string replace_all(std::string text, const std::string& key, const std::string& value) {
  for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size()))
    text.replace(at, key.size(), value);
  return text;
}

}  // namespace

EvalConfig load_eval_config(const Config& config) {
  config.expect_only({"max_steps", "episode_timeout_s", "stack_ready_timeout_s", "domains", "bootstrap", "sets", "stack",
                      "report"});
  EvalConfig c;
  c.max_steps = static_cast<int>(config.get_int("max_steps", 1, 100000));
  c.episode_timeout_s = config.get_double("episode_timeout_s", 0.1, 86400);
  c.stack_ready_timeout_s = config.get_double("stack_ready_timeout_s", 0.1, 3600);
  const Config domains = config.section("domains");
  domains.expect_only({"first", "last", "lock_dir", "presence_check_s"});
  // The services accept --domain 0-230 (common/src/service.cpp).
  c.first_domain = static_cast<int>(domains.get_int("first", 0, 230));
  c.last_domain = static_cast<int>(domains.get_int("last", c.first_domain, 230));
  c.domain_lock_dir = domains.get_string("lock_dir");
  c.presence_check_s = domains.get_double("presence_check_s", 0.0, 60);
  const Config bootstrap = config.section("bootstrap");
  bootstrap.expect_only({"resamples", "seed"});
  c.bootstrap.resamples = static_cast<int>(bootstrap.get_int("resamples", 100, 10000000));
  c.bootstrap.seed = static_cast<uint64_t>(bootstrap.get_int("seed", 0, (1LL << 62)));
  const Config sets = config.section("sets");
  sets.expect_only({"cache_dir", "episodes", "buildings"});
  c.sets_cache_dir = sets.get_string("cache_dir");
  c.set_episodes = sets.get_string("episodes");
  c.set_buildings = sets.get_string("buildings");
  const Config stack = config.section("stack");
  stack.expect_only({"bin_dir"});
  c.stack_bin_dir = stack.get_string("bin_dir", "");
  const Config report = config.section("report");
  report.expect_only({"gnuplot", "maps_per_class", "map_command", "map3d_command"});
  c.gnuplot = report.get_string("gnuplot", "gnuplot");
  c.maps_per_class = static_cast<int>(report.get_int("maps_per_class", 0, 100));
  c.map_command = report.get_string_list("map_command");
  c.map3d_command = report.get_string_list("map3d_command");
  return c;
}

std::string expand_set_path(const std::string& pattern, const std::string& cache_dir, const std::string& set) {
  return replace_all(replace_all(pattern, "{cache}", cache_dir), "{set}", set);
}

std::optional<std::string> skills_problem(const std::string& config_dir) {
  namespace fs = std::filesystem;
  const fs::path file = fs::path(config_dir) / "deliberator.yaml";
  if (!fs::exists(file)) return file.string() + " is missing: the stack has no deliberator settings";
  const std::string skills_dir = Config::load(file.string()).get_string("skills_dir");
  const fs::path dir = fs::path(skills_dir).is_relative() ? fs::path(config_dir) / skills_dir : fs::path(skills_dir);
  std::error_code error;  // a missing folder reads as empty
  for (const auto& entry : fs::directory_iterator(dir, error)) {
    if (entry.path().extension() == ".md") return std::nullopt;
  }
  return file.string() + ": skills_dir '" + skills_dir + "' (" + dir.lexically_normal().string() +
         ") holds no skill files: the deliberator will run its built-in skills";
}

}  // namespace fsnav::eval
