#pragma once
// A skill: one deliberative loop declared in skills/<name>.md (paper appendix). YAML
// frontmatter names the loop, its triggers, backend, per-invocation budget and reply
// schema; the Markdown body holds the prompts, one "## <section>" per prompt, with
// {{placeholders}} the runtime fills.
#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

#include "fsnav.h"
#include "fsnav/common/expected.hpp"
#include "vlm.pb.h"

namespace fsnav::deliberator {

// The paper's per-invocation caps (appendix table): a spec may ask for less, never more.
inline constexpr int kMaxRounds = 3;
inline constexpr int kMaxImagesPerCall = 2;
inline constexpr double kMaxWallClockS = 180.0;  // the per-decision watchdog

struct SkillBudget {
  int rounds = 1;
  int images_per_call = 0;
  double wall_clock_s = 60;
};

struct SkillSpec {
  std::string name;
  std::vector<fsnav_msg_TriggerKind> triggers;
  std::string backend;
  vlm::Task task = vlm::TASK_UNSPECIFIED;
  vlm::Purpose purpose = vlm::PURPOSE_DELIBERATION;
  SkillBudget budget;
  nlohmann::json reply_schema;
  std::map<std::string, std::string> prompts;  // section -> template
  std::string source;                          // the file, or "built-in"

  bool handles(fsnav_msg_TriggerKind kind) const;
  const std::string& prompt(const std::string& section) const;  // the section must exist (checked at load)
};

// The four loops the runtime knows, with what each needs from its spec.
struct SkillShape {
  std::string name;
  vlm::Task task;
  vlm::Purpose purpose;
  std::vector<std::string> sections;      // required prompt sections
  std::vector<std::string> placeholders;  // allowed in any of them
};
const std::vector<SkillShape>& skill_shapes();

// Trigger names as written in specs: contact_stall, no_displacement, distant_frontier,
// frontier_exhaustion, floor_stall.
const char* trigger_name(fsnav_msg_TriggerKind kind);

// Parses and validates one spec; the error names the source and the problem.
Expected<SkillSpec, std::string> parse_skill(const std::string& text, const std::string& source);

// Replaces every {{key}} of `templ` with values.at(key); unknown keys are left as they are
// (parse_skill already rejected templates with placeholders outside the skill's set).
std::string fill_prompt(const std::string& templ, const std::map<std::string, std::string>& values);

}  // namespace fsnav::deliberator
