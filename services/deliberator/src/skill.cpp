#include "fsnav/deliberator/skill.hpp"

#include <algorithm>
#include <regex>
#include <set>
#include <sstream>

#include "fsnav/common/config.hpp"
#include "fsnav/vlm_reply/schema_check.hpp"

namespace fsnav::deliberator {

namespace {

const std::vector<std::pair<fsnav_msg_TriggerKind, const char*>>& trigger_names() {
  static const std::vector<std::pair<fsnav_msg_TriggerKind, const char*>> names{
      {fsnav_msg_TRIGGER_CONTACT_STALL, "contact_stall"},
      {fsnav_msg_TRIGGER_NO_DISPLACEMENT, "no_displacement"},
      {fsnav_msg_TRIGGER_DISTANT_FRONTIER, "distant_frontier"},
      {fsnav_msg_TRIGGER_FRONTIER_EXHAUSTION, "frontier_exhaustion"},
      {fsnav_msg_TRIGGER_FLOOR_STALL, "floor_stall"}};
  return names;
}

// The only backend a skill can name today: whatever backend the proxy is serving (it
// hot-swaps them). A per-skill backend would need a routing field in the proto.
const std::vector<std::string> kBackends{"vlm_proxy"};

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string::npos) return "";
  const auto last = text.find_last_not_of(" \t\r\n");
  return text.substr(first, last - first + 1);
}

struct Split {
  std::string frontmatter;
  std::string body;
};

Expected<Split, std::string> split_frontmatter(const std::string& text) {
  if (text.rfind("---\n", 0) != 0) return unexpected(std::string("does not start with a '---' frontmatter line"));
  const auto end = text.find("\n---", 3);
  if (end == std::string::npos) return unexpected(std::string("frontmatter is not closed by a '---' line"));
  const auto body_start = text.find('\n', end + 4);
  return Split{text.substr(4, end - 3), body_start == std::string::npos ? "" : text.substr(body_start + 1)};
}

std::map<std::string, std::string> prompt_sections(const std::string& body) {
  std::map<std::string, std::string> sections;
  std::istringstream in(body);
  std::string line, current, content;
  auto flush = [&] {
    if (!current.empty()) sections[current] = trim(content);
  };
  while (std::getline(in, line)) {
    if (line.rfind("## ", 0) == 0) {
      flush();
      current = trim(line.substr(3));
      content.clear();
    } else if (!current.empty()) {
      content += line + "\n";
    }
  }
  flush();
  return sections;
}

const SkillShape* shape_of(const std::string& name) {
  for (const auto& shape : skill_shapes()) {
    if (shape.name == name) return &shape;
  }
  return nullptr;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

std::optional<std::string> check_placeholders(const SkillShape& shape, const std::string& section,
                                              const std::string& templ) {
  static const std::regex placeholder(R"(\{\{\s*([A-Za-z_]+)\s*\}\})");
  for (auto it = std::sregex_iterator(templ.begin(), templ.end(), placeholder); it != std::sregex_iterator(); ++it) {
    const std::string key = (*it)[1];
    if (std::find(shape.placeholders.begin(), shape.placeholders.end(), key) == shape.placeholders.end()) {
      return "prompt section '" + section + "' uses unknown placeholder {{" + key + "}} (allowed: " +
             joined(shape.placeholders) + ")";
    }
  }
  return std::nullopt;
}

SkillSpec parse_frontmatter(const Config& front, const std::string& source) {
  front.expect_only({"name", "description", "triggers", "backend", "budget", "reply_schema"});
  SkillSpec spec;
  spec.source = source;
  std::vector<std::string> names;
  for (const auto& shape : skill_shapes()) names.push_back(shape.name);
  spec.name = front.get_one_of("name", names);
  std::vector<std::string> allowed_triggers;
  for (const auto& [kind, name] : trigger_names()) allowed_triggers.push_back(name);
  for (const auto& trigger : front.get_string_list("triggers")) {
    auto known = std::find_if(trigger_names().begin(), trigger_names().end(),
                              [&](const auto& entry) { return trigger == entry.second; });
    if (known == trigger_names().end()) {
      throw ConfigError(source + ": triggers: unknown trigger '" + trigger + "' (allowed: " +
                        joined(allowed_triggers) + ")");
    }
    spec.triggers.push_back(known->first);
  }
  if (spec.triggers.empty()) throw ConfigError(source + ": triggers: the list is empty");
  spec.backend = front.get_one_of("backend", kBackends);
  const Config budget = front.section("budget");
  budget.expect_only({"rounds", "images_per_call", "wall_clock_s"});
  spec.budget.rounds = static_cast<int>(budget.get_int("rounds", 1, kMaxRounds));
  spec.budget.images_per_call = static_cast<int>(budget.get_int("images_per_call", 0, kMaxImagesPerCall));
  spec.budget.wall_clock_s = budget.get_double("wall_clock_s", 1.0, kMaxWallClockS);
  return spec;
}

}  // namespace

const std::vector<SkillShape>& skill_shapes() {
  static const std::vector<SkillShape> shapes{
      {"recovery", vlm::TASK_ESCAPE_HEADING, vlm::PURPOSE_DELIBERATION, {"system", "escape"},
       {"goal", "tried_headings", "round", "rounds"}},
      {"distant_frontier", vlm::TASK_FRONTIER_CHOICE, vlm::PURPOSE_DELIBERATION,
       {"system", "text_round", "image_round", "one_shot"},
       {"goal", "affinities", "candidates", "requested", "max_images"}},
      {"rescan", vlm::TASK_RESCAN, vlm::PURPOSE_DELIBERATION, {"system", "montage"}, {"goal", "floor", "views"}},
      {"floor_change", vlm::TASK_FLOOR_CHANGE, vlm::PURPOSE_FLOOR, {"system", "summaries"},
       {"goal", "current_floor", "floors", "affinities"}},
  };
  return shapes;
}

const char* trigger_name(fsnav_msg_TriggerKind kind) {
  for (const auto& [k, name] : trigger_names()) {
    if (k == kind) return name;
  }
  return "unknown";
}

bool SkillSpec::handles(fsnav_msg_TriggerKind kind) const {
  return std::find(triggers.begin(), triggers.end(), kind) != triggers.end();
}

const std::string& SkillSpec::prompt(const std::string& section) const { return prompts.at(section); }

Expected<SkillSpec, std::string> parse_skill(const std::string& text, const std::string& source) {
  auto split = split_frontmatter(text);
  if (!split) return unexpected(source + ": " + split.error());
  SkillSpec spec;
  std::string schema_text;
  try {
    const Config front = Config::parse(split->frontmatter, source);
    spec = parse_frontmatter(front, source);
    schema_text = front.get_string("reply_schema");
  } catch (const std::exception& e) {
    return unexpected(std::string(e.what()));
  }
  const SkillShape& shape = *shape_of(spec.name);
  spec.task = shape.task;
  spec.purpose = shape.purpose;
  spec.reply_schema = nlohmann::json::parse(schema_text, nullptr, false);
  if (spec.reply_schema.is_discarded()) return unexpected(source + ": reply_schema: not valid JSON");
  if (auto bad = vlm_reply::check_schema_is_supported(spec.reply_schema)) return unexpected(source + ": reply_schema: " + *bad);
  if (spec.reply_schema.value("type", "") != "object" || !spec.reply_schema.contains("required")) {
    return unexpected(source + ": reply_schema: must be an object schema with a 'required' list");
  }
  spec.prompts = prompt_sections(split->body);
  for (const auto& section : shape.sections) {
    auto found = spec.prompts.find(section);
    if (found == spec.prompts.end() || found->second.empty()) {
      return unexpected(source + ": prompt section '## " + section + "' is missing or empty (" + spec.name +
                        " needs: " + joined(shape.sections) + ")");
    }
  }
  for (const auto& [section, templ] : spec.prompts) {
    if (auto bad = check_placeholders(shape, section, templ)) return unexpected(source + ": " + *bad);
  }
  return spec;
}

std::string fill_prompt(const std::string& templ, const std::map<std::string, std::string>& values) {
  std::string out;
  size_t pos = 0;
  while (pos < templ.size()) {
    const auto open = templ.find("{{", pos);
    if (open == std::string::npos) break;
    const auto close = templ.find("}}", open + 2);
    if (close == std::string::npos) break;
    out += templ.substr(pos, open - pos);
    const std::string key = trim(templ.substr(open + 2, close - open - 2));
    auto value = values.find(key);
    out += value != values.end() ? value->second : templ.substr(open, close + 2 - open);
    pos = close + 2;
  }
  return out + templ.substr(pos);
}

}  // namespace fsnav::deliberator
