#include "fsnav/deliberator/settings.hpp"

#include <filesystem>

namespace fsnav::deliberator {

namespace {

std::string resolve(const std::string& path, const std::string& base) {
  if (path.empty() || std::filesystem::path(path).is_absolute()) return path;
  return (std::filesystem::path(base) / path).lexically_normal().string();
}

}  // namespace

DeliberatorSettings load_deliberator_settings(const Config& config, const std::string& config_dir) {
  config.expect_only({"proxy_address", "skills_dir", "knowledge_graph", "reload_check_s", "call_timeout_s",
                      "memory_timeout_s", "retrigger_min_steps", "recovery", "frontier", "rescan"});
  DeliberatorSettings s;
  s.proxy_address = config.get_string("proxy_address");
  s.skills_dir = resolve(config.get_string("skills_dir"), config_dir);
  s.knowledge_graph = resolve(config.get_string("knowledge_graph"), config_dir);
  s.reload_check_s = config.get_double("reload_check_s", 0.1, 3600);
  s.call_timeout_s = config.get_double("call_timeout_s", 0.1, 180);
  s.memory_timeout_s = config.get_double("memory_timeout_s", 0.05, 30);
  s.retrigger_min_steps = static_cast<int>(config.get_int("retrigger_min_steps", 15, 500));

  const Config r = config.section("recovery");
  r.expect_only({"same_stall_steps", "same_stall_radius_m", "forward_steps", "turn_deg", "disable_radius_m"});
  s.recovery.same_stall_steps = static_cast<int>(r.get_int("same_stall_steps", 1, 500));
  s.recovery.same_stall_radius_m = r.get_double("same_stall_radius_m", 0.05, 10);
  s.recovery.forward_steps = static_cast<int>(r.get_int("forward_steps", 1, 20));
  s.recovery.turn_deg = r.get_double("turn_deg", 1, 180);
  s.recovery.disable_radius_m = r.get_double("disable_radius_m", 0.1, 10);

  const Config f = config.section("frontier");
  f.expect_only({"max_candidates", "validity_steps", "one_shot_max_images", "retrieve_items", "objects_per_candidate",
                 "text_commit_needs_view"});
  s.frontier.max_candidates = static_cast<int>(f.get_int("max_candidates", 2, 26));
  s.frontier.validity_steps = static_cast<int>(f.get_int("validity_steps", 1, 500));
  s.frontier.one_shot_max_images = static_cast<int>(f.get_int("one_shot_max_images", 1, 8));
  s.frontier.retrieve_items = static_cast<int>(f.get_int("retrieve_items", 1, 32));
  s.frontier.objects_per_candidate = static_cast<int>(f.get_int("objects_per_candidate", 0, 16));
  s.frontier.text_commit_needs_view = f.get_bool("text_commit_needs_view");

  const Config m = config.section("rescan");
  m.expect_only({"per_floor", "montage_tiles", "validity_steps"});
  s.rescan.per_floor = static_cast<int>(m.get_int("per_floor", 0, 2));
  s.rescan.montage_tiles = static_cast<int>(m.get_int("montage_tiles", 1, 8));
  s.rescan.validity_steps = static_cast<int>(m.get_int("validity_steps", 1, 500));
  return s;
}

}  // namespace fsnav::deliberator
