#include "fsnav/eval/arms.hpp"

#include <algorithm>

namespace fsnav::eval {

namespace {

std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

Arm read_arm(const Config& arms, const std::string& name) {
  const Config section = arms.section(name);
  section.expect_only({"label", "frontier_choice", "evidence", "semantic_grid", "rescan", "slow_layer", "occlusion_check"});
  Arm arm;
  arm.name = name;
  arm.label = section.get_string("label", name);
  const std::string choice = section.get_one_of("frontier_choice", {"deliberate_far", "argmax", "deliberate_all"});
  arm.ablation.frontier_choice = choice == "argmax"           ? FrontierChoice::Argmax
                                 : choice == "deliberate_all" ? FrontierChoice::DeliberateAll
                                                              : FrontierChoice::DeliberateFar;
  arm.ablation.evidence =
      section.get_one_of("evidence", {"adaptive", "one_shot"}) == "one_shot" ? EvidenceMode::OneShot : EvidenceMode::Adaptive;
  arm.ablation.semantic_grid = section.get_bool("semantic_grid");
  arm.ablation.rescan = section.get_bool("rescan");
  arm.ablation.slow_layer = section.get_bool("slow_layer");
  arm.ablation.occlusion_check = section.get_bool("occlusion_check", true);  // optional: the arms before it had it on
  return arm;
}

}  // namespace

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> items;
  size_t begin = 0;
  while (begin <= text.size()) {
    const size_t comma = std::min(text.find(',', begin), text.size());
    const std::string item = text.substr(begin, comma - begin);
    if (!item.empty()) items.push_back(item);
    begin = comma + 1;
  }
  return items;
}

ArmCatalog load_arms(const Config& config) {
  config.expect_only({"arms", "default"});
  ArmCatalog catalog;
  const Config arms = config.section("arms");
  for (const auto& name : arms.keys()) catalog.arms.push_back(read_arm(arms, name));
  if (catalog.arms.empty()) throw ConfigError(config.source() + ": 'arms' defines no arm");
  catalog.default_arms = config.get_string_list("default");
  std::vector<std::string> known;
  for (const auto& arm : catalog.arms) known.push_back(arm.name);
  for (const auto& name : catalog.default_arms)
    if (!find_arm(catalog, name))
      throw ConfigError(config.source() + ": key 'default' names arm '" + name + "' (allowed: " + join(known) + ")");
  return catalog;
}

const Arm* find_arm(const ArmCatalog& catalog, const std::string& name) {
  const auto it = std::find_if(catalog.arms.begin(), catalog.arms.end(), [&](const Arm& a) { return a.name == name; });
  return it == catalog.arms.end() ? nullptr : &*it;
}

std::vector<Arm> select_arms(const ArmCatalog& catalog, const std::string& names) {
  const std::vector<std::string> wanted = names.empty() ? catalog.default_arms : split_list(names);
  std::vector<std::string> known;
  for (const auto& arm : catalog.arms) known.push_back(arm.name);
  for (const auto& name : wanted)
    if (!find_arm(catalog, name)) throw ConfigError("--arms: unknown arm '" + name + "' (allowed: " + join(known) + ")");
  std::vector<Arm> selected;
  for (const auto& arm : catalog.arms)
    if (std::find(wanted.begin(), wanted.end(), arm.name) != wanted.end()) selected.push_back(arm);
  if (selected.empty()) throw ConfigError("--arms: no arm selected (allowed: " + join(known) + ")");
  return selected;
}

}  // namespace fsnav::eval
