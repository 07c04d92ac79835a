// The compiled-in registry: what the runtime uses for a skill whose file is missing or
// invalid. Same loops, same caps, terser prompts; each one is parsed by the same loader.
// The reply schemas are not written here: `{schema}` becomes the skill file's own, compiled in
// from skills/<name>.md at build time (fsnav/vlm_reply/skill_schemas.hpp).
#include "fsnav/deliberator/builtin_skills.hpp"

#include <algorithm>
#include <string_view>

#include "fsnav/vlm_reply/skill_schemas.hpp"

namespace fsnav::deliberator {

namespace {

constexpr const char* kRecovery = R"(---
name: recovery
triggers: [contact_stall, no_displacement]
backend: vlm_proxy
budget: {rounds: 3, images_per_call: 1, wall_clock_s: 60}
reply_schema: {schema}
---
## system
You steer an indoor robot that is stuck while searching for a {{goal}}. Answer only with one JSON object.
## escape
The image is the robot's current forward view (79° wide). Give the heading, in degrees relative to straight
ahead (positive = left, -180..180), towards open floor it can drive into. Already tried, do not repeat within
20°: {{tried_headings}}. Round {{round}} of {{rounds}}.
Reply: {"heading_deg": <number>, "reason": "<short>"}
)";

constexpr const char* kDistantFrontier = R"(---
name: distant_frontier
triggers: [distant_frontier]
backend: vlm_proxy
budget: {rounds: 3, images_per_call: 2, wall_clock_s: 90}
reply_schema: {schema}
---
## system
You choose where an indoor robot searching for a {{goal}} explores next, among distant frontiers. Answer only with one JSON object.
## text_round
Rooms where a {{goal}} is usually found: {{affinities}}.
Candidates:
{{candidates}}
Commit {"decision": "commit", "choice": "<letter>"} or ask to see at most {{max_images}}:
{"decision": "request_images", "candidates": ["<letter>"]}
## image_round
Rooms where a {{goal}} is usually found: {{affinities}}.
Candidates:
{{candidates}}
The images are remembered views towards candidates {{requested}}. Reply {"decision": "commit", "choice": "<letter>"},
or {"decision": "no_preference"} when no candidate looks more promising than the others.
## one_shot
Rooms where a {{goal}} is usually found: {{affinities}}.
Candidates:
{{candidates}}
The images are remembered views towards the candidates. Reply {"decision": "commit", "choice": "<letter>"},
or {"decision": "no_preference"} when no candidate looks more promising than the others.
)";

constexpr const char* kRescan = R"(---
name: rescan
triggers: [frontier_exhaustion]
backend: vlm_proxy
budget: {rounds: 1, images_per_call: 1, wall_clock_s: 60}
reply_schema: {schema}
---
## system
An indoor robot searching for a {{goal}} has no unexplored frontier left on floor {{floor}}. Answer only with one JSON object.
## montage
The image is a grid of numbered remembered views:
{{views}}
Does a view show a door, corridor, archway or staircase into unexplored space?
Reply {"found": true, "view": <number>} or {"found": false}.
)";

constexpr const char* kFloorChange = R"(---
name: floor_change
triggers: [floor_stall]
backend: vlm_proxy
budget: {rounds: 1, images_per_call: 0, wall_clock_s: 30}
reply_schema: {schema}
---
## system
An indoor robot searching a multi-storey house for a {{goal}} has stalled on floor {{current_floor}}. Answer only with one JSON object.
## summaries
Rooms where a {{goal}} is usually found: {{affinities}}.
Choices (a floor not visited yet is known only from a stair that leads there):
{{floors}}
Reply {"move": "stay"}, or {"move": "up" or "down", "stair": "<S1, S2, ...>"} to take that stair.
)";

// `markdown` with its `{schema}` replaced by `schema` as a YAML block.
std::string with_schema(std::string_view markdown, std::string_view schema) {
  std::string block = "|\n";
  for (size_t start = 0; start < schema.size();) {
    const size_t end = std::min(schema.find('\n', start), schema.size());
    block.append("  ").append(schema.substr(start, end - start)).append("\n");
    start = end + 1;
  }
  std::string out(markdown);
  const std::string_view placeholder = "{schema}\n";
  out.replace(out.find(placeholder), placeholder.size(), block);
  return out;
}

}  // namespace

const std::vector<BuiltinSkill>& builtin_skills() {
  static const std::vector<BuiltinSkill> skills{
      {"recovery", with_schema(kRecovery, vlm_reply::kEscapeHeadingSchema)},
      {"distant_frontier", with_schema(kDistantFrontier, vlm_reply::kFrontierChoiceSchema)},
      {"rescan", with_schema(kRescan, vlm_reply::kRescanSchema)},
      {"floor_change", with_schema(kFloorChange, vlm_reply::kFloorChangeSchema)}};
  return skills;
}

}  // namespace fsnav::deliberator
