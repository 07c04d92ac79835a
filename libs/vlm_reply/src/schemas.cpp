#include "fsnav/vlm_reply/schemas.hpp"

#include <map>

#include "fsnav/vlm_reply/schema_check.hpp"

namespace fsnav::vlm_reply {

namespace {

// What the schemas cannot say. The subset of JSON Schema they are written in (schema_check.hpp)
// has no conditionals (if/then, oneOf) and no minLength: OpenAI-compatible structured output
// takes only such plain schemas, and the skills send theirs as response_format. So a field
// required by another field's value, and a label that must not be empty, are checked here,
// after the schema.
std::optional<std::string> required_when(const nlohmann::json& r, const char* key, const char* when) {
  if (!r.contains(key)) return std::string("missing \"") + key + "\" (required when " + when + ")";
  return std::nullopt;
}

std::optional<std::string> non_empty(const nlohmann::json& r, const char* key, const char* what) {
  if (r.contains(key) && r[key].is_string() && r[key].get<std::string>().empty())
    return std::string("\"") + key + "\" must be " + what;
  return std::nullopt;
}

std::optional<std::string> check_conditions(vlm::Task task, const nlohmann::json& r) {
  switch (task) {
    case vlm::TASK_FRONTIER_CHOICE:
      if (r["decision"] == "commit") {
        if (auto e = required_when(r, "choice", "decision is \"commit\"")) return e;
        return non_empty(r, "choice", "a non-empty candidate label");
      }
      if (r["decision"] == "no_preference") return std::nullopt;
      return required_when(r, "candidates", "decision is \"request_images\"");
    case vlm::TASK_RESCAN:
      return r["found"].get<bool>() ? required_when(r, "view", "found is true") : std::nullopt;
    case vlm::TASK_FLOOR_CHANGE:
      if (r["move"] == "stay") return std::nullopt;
      if (auto e = required_when(r, "stair", "move is \"up\" or \"down\"")) return e;
      return non_empty(r, "stair", "a non-empty stair label");
    default:
      return std::nullopt;
  }
}

// The task's schema, parsed once.
const nlohmann::json* parsed_schema(vlm::Task task) {
  static const std::map<vlm::Task, nlohmann::json> schemas = [] {
    std::map<vlm::Task, nlohmann::json> out;
    for (vlm::Task t : {vlm::TASK_FRONTIER_CHOICE, vlm::TASK_VERIFY, vlm::TASK_ESCAPE_HEADING, vlm::TASK_RESCAN,
                        vlm::TASK_FLOOR_CHANGE})
      out[t] = nlohmann::json::parse(reply_schema(t));
    return out;
  }();
  const auto found = schemas.find(task);
  return found == schemas.end() ? nullptr : &found->second;
}

}  // namespace

std::string_view reply_schema(vlm::Task task) {
  switch (task) {
    case vlm::TASK_FRONTIER_CHOICE: return kFrontierChoiceSchema;
    case vlm::TASK_VERIFY: return kVerifySchema;
    case vlm::TASK_ESCAPE_HEADING: return kEscapeHeadingSchema;
    case vlm::TASK_RESCAN: return kRescanSchema;
    case vlm::TASK_FLOOR_CHANGE: return kFloorChangeSchema;
    default: return {};
  }
}

std::string_view task_name(vlm::Task task) {
  switch (task) {
    case vlm::TASK_FRONTIER_CHOICE: return "frontier_choice";
    case vlm::TASK_VERIFY: return "verify";
    case vlm::TASK_ESCAPE_HEADING: return "escape_heading";
    case vlm::TASK_RESCAN: return "rescan";
    case vlm::TASK_FLOOR_CHANGE: return "floor_change";
    default: return "unspecified";
  }
}

std::optional<std::string> check_task_reply(vlm::Task task, const nlohmann::json& reply) {
  if (!reply.is_object()) return std::string("reply is not a JSON object");
  const nlohmann::json* schema = parsed_schema(task);
  if (!schema) return std::string("no schema for an unspecified task");
  if (auto violation = check_schema(*schema, reply)) return violation;
  return check_conditions(task, reply);
}

}  // namespace fsnav::vlm_reply
