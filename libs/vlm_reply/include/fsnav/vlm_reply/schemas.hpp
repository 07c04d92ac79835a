#pragma once
// The JSON each typed task must return (docs/vlm_proxy.md). The proxy and the gate
// include this header: the schemas go to the model as response_format, and
// check_task_reply() is the one place that decides whether a parsed reply is usable.
//
//   frontier choice  {"decision":"commit","choice":"B","reason":"..."}
//                    {"decision":"request_images","candidates":["B","C"]}   (1–2 labels)
//   verify           {"is_target": true, "confidence": 0.8}                 (confidence in [0, 1])
//   escape heading   {"heading_deg": 90, "reason": "..."}   relative to the robot's heading,
//                                                           counter-clockwise, (-180, 180]
//   rescan           {"found": true, "view": 3, "reason": "..."}            (view: the image's number)
//   floor change     {"change": true, "floor": 1}                           (floor required when change)
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <string_view>

#include "vlm.pb.h"

namespace fsnav::vlm_reply {

inline constexpr std::string_view kFrontierChoiceSchema = R"({"type":"object","properties":{)"
    R"("decision":{"type":"string","enum":["commit","request_images"]},)"
    R"("choice":{"type":"string"},)"
    R"("candidates":{"type":"array","items":{"type":"string"},"minItems":1,"maxItems":2},)"
    R"("reason":{"type":"string"}},"required":["decision"]})";

inline constexpr std::string_view kVerifySchema = R"({"type":"object","properties":{)"
    R"("is_target":{"type":"boolean"},)"
    R"("confidence":{"type":"number","minimum":0,"maximum":1}},"required":["is_target","confidence"]})";

inline constexpr std::string_view kEscapeHeadingSchema = R"({"type":"object","properties":{)"
    R"("heading_deg":{"type":"number","minimum":-180,"maximum":180},)"
    R"("reason":{"type":"string"}},"required":["heading_deg"]})";

inline constexpr std::string_view kRescanSchema = R"({"type":"object","properties":{)"
    R"("found":{"type":"boolean"},)"
    R"("view":{"type":"integer","minimum":1},)"
    R"("reason":{"type":"string"}},"required":["found"]})";

inline constexpr std::string_view kFloorChangeSchema = R"({"type":"object","properties":{)"
    R"("move":{"type":"string","enum":["stay","up","down"]},)"
    R"("stair":{"type":"string"}},"required":["move"]})";

// The schema of a task; empty for TASK_UNSPECIFIED.
std::string_view reply_schema(vlm::Task task);

// Lower-case task name as used in logs and replay files ("frontier_choice", ...).
std::string_view task_name(vlm::Task task);

// nullopt when `reply` satisfies the task's schema, otherwise what is wrong with it.
std::optional<std::string> check_task_reply(vlm::Task task, const nlohmann::json& reply);

}  // namespace fsnav::vlm_reply
