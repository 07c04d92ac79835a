#include "fsnav/deliberator/skill_registry.hpp"

#include <spdlog/spdlog.h>

#include <fstream>
#include <sstream>

#include "fsnav/deliberator/builtin_skills.hpp"

namespace fsnav::deliberator {

namespace {

Expected<SkillSpec, std::string> load_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return unexpected(path.string() + ": cannot be read (missing?)");
  std::stringstream text;
  text << in.rdbuf();
  return parse_skill(text.str(), path.string());
}

}  // namespace

SkillRegistry::SkillRegistry(std::filesystem::path directory) : directory_(std::move(directory)) {}

std::vector<SkillLoadProblem> SkillRegistry::load() {
  std::vector<SkillLoadProblem> problems;
  std::map<std::string, SkillSpec> loaded;
  for (const auto& builtin : builtin_skills()) {
    auto spec = load_file(directory_ / (builtin.name + ".md"));
    if (spec && spec->name != builtin.name) {
      spec = unexpected(spec->source + ": declares name '" + spec->name + "' but the file is for '" + builtin.name + "'");
    }
    if (spec) {
      loaded.emplace(builtin.name, std::move(*spec));
      continue;
    }
    problems.push_back({builtin.name, spec.error()});
    ++fallbacks_total_;
    auto fallback = parse_skill(builtin.markdown, "built-in " + builtin.name);
    fallback->source = "built-in";
    spdlog::warn("skill {}: using the built-in entry: {}", builtin.name, spec.error());
    loaded.emplace(builtin.name, std::move(*fallback));
  }
  skills_ = std::move(loaded);
  stamps_ = stamps();
  ++loads_;
  std::string summary;
  for (const auto& [name, spec] : skills_) summary += " " + name + "(" + spec.source + ")";
  spdlog::info("skills loaded:{} ({} built-in fallbacks so far)", summary, fallbacks_total_);
  return problems;
}

std::map<std::string, std::filesystem::file_time_type> SkillRegistry::stamps() const {
  std::map<std::string, std::filesystem::file_time_type> out;
  for (const auto& builtin : builtin_skills()) {
    std::error_code error;
    const auto stamp = std::filesystem::last_write_time(directory_ / (builtin.name + ".md"), error);
    if (!error) out[builtin.name] = stamp;
  }
  return out;
}

bool SkillRegistry::reload_if_changed() {
  if (stamps() == stamps_) return false;
  spdlog::info("skill files changed in {}: reloading", directory_.string());
  load();
  return true;
}

const SkillSpec* SkillRegistry::for_trigger(fsnav_msg_TriggerKind kind) const {
  for (const auto& [name, spec] : skills_) {
    if (spec.handles(kind)) return &spec;
  }
  return nullptr;
}

const SkillSpec* SkillRegistry::by_name(const std::string& name) const {
  auto it = skills_.find(name);
  return it == skills_.end() ? nullptr : &it->second;
}

size_t SkillRegistry::fallbacks_now() const {
  size_t n = 0;
  for (const auto& [name, spec] : skills_) n += spec.source == "built-in" ? 1 : 0;
  return n;
}

}  // namespace fsnav::deliberator
