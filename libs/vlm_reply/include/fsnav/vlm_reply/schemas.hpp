#pragma once
// The JSON each typed task must return (docs/vlm_proxy.md). The proxy and the gate
// include this header: the schemas go to the model as response_format, and
// check_task_reply() is the one place that decides whether a parsed reply is usable.
//
//   frontier choice  {"decision":"commit","choice":"B","reason":"..."}
//                    {"decision":"request_images","candidates":["B","C"]}   (1–2 labels)
//                    {"decision":"no_preference"}    (no candidate stands out: the base keeps its own)
//   verify           {"is_target": true, "confidence": 0.8}                 (confidence in [0, 1])
//   escape heading   {"heading_deg": 90, "reason": "..."}   relative to the robot's heading,
//                                                           counter-clockwise, (-180, 180]
//   rescan           {"found": true, "view": 3, "reason": "..."}            (view: the image's number)
//   floor change     {"move": "up", "stair": "S1"} or {"move": "stay"}      (stair required when up/down)
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <string_view>

#include "fsnav/vlm_reply/skill_schemas.hpp"
#include "vlm.pb.h"

namespace fsnav::vlm_reply {

// The skills' schemas (kFrontierChoiceSchema: distant_frontier, kEscapeHeadingSchema: recovery,
// kRescanSchema: rescan, kFloorChangeSchema: floor_change) are generated at build time from the
// `reply_schema` of skills/<name>.md, their one source. The gate's verify schema is written here only.
inline constexpr std::string_view kVerifySchema = R"({"type":"object","properties":{)"
    R"("is_target":{"type":"boolean"},)"
    R"("confidence":{"type":"number","minimum":0,"maximum":1}},"required":["is_target","confidence"]})";

// The schema of a task; empty for TASK_UNSPECIFIED.
std::string_view reply_schema(vlm::Task task);

// Lower-case task name as used in logs and replay files ("frontier_choice", ...).
std::string_view task_name(vlm::Task task);

// nullopt when `reply` satisfies the task's schema (check_schema, the one schema validator) and
// the rules a schema of that subset cannot state (a field required by another's value, a label
// that must not be empty); otherwise what is wrong with it.
std::optional<std::string> check_task_reply(vlm::Task task, const nlohmann::json& reply);

}  // namespace fsnav::vlm_reply
