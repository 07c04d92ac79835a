#include "fsnav/vlm_reply/schemas.hpp"

namespace fsnav::vlm_reply {

namespace {

std::optional<std::string> require(const nlohmann::json& reply, const char* key, bool ok, const char* expected) {
  if (!reply.contains(key)) return std::string("missing \"") + key + "\"";
  if (!ok) return std::string("\"") + key + "\" must be " + expected;
  return std::nullopt;
}

bool is_number_in(const nlohmann::json& value, double low, double high) {
  return value.is_number() && value.get<double>() >= low && value.get<double>() <= high;
}

std::optional<std::string> check_frontier(const nlohmann::json& r) {
  const auto decision = r.value("decision", nlohmann::json());
  if (auto e = require(r, "decision", decision.is_string(), "\"commit\" or \"request_images\"")) return e;
  if (decision == "commit") {
    const bool ok = r.contains("choice") && r["choice"].is_string() && !r["choice"].get<std::string>().empty();
    return require(r, "choice", ok, "a non-empty candidate label");
  }
  if (decision == "request_images") {
    const auto& c = r.value("candidates", nlohmann::json());
    bool ok = c.is_array() && !c.empty() && c.size() <= 2;
    for (const auto& label : c) ok = ok && label.is_string();
    return require(r, "candidates", ok, "an array of 1 or 2 candidate labels");
  }
  return std::string("\"decision\" must be \"commit\" or \"request_images\"");
}

std::optional<std::string> check_verify(const nlohmann::json& r) {
  if (auto e = require(r, "is_target", r.contains("is_target") && r["is_target"].is_boolean(), "a boolean")) return e;
  return require(r, "confidence", r.contains("confidence") && is_number_in(r["confidence"], 0.0, 1.0),
                 "a number in [0, 1]");
}

std::optional<std::string> check_escape(const nlohmann::json& r) {
  return require(r, "heading_deg", r.contains("heading_deg") && is_number_in(r["heading_deg"], -180.0, 180.0),
                 "a number in [-180, 180]");
}

std::optional<std::string> check_rescan(const nlohmann::json& r) {
  if (auto e = require(r, "found", r.contains("found") && r["found"].is_boolean(), "a boolean")) return e;
  if (!r["found"].get<bool>()) return std::nullopt;
  return require(r, "view", r.contains("view") && r["view"].is_number_integer() && r["view"].get<long>() >= 1,
                 "an integer ≥ 1 when found is true");
}

std::optional<std::string> check_floor(const nlohmann::json& r) {
  const bool known_move = r.contains("move") && r["move"].is_string() &&
                          (r["move"] == "stay" || r["move"] == "up" || r["move"] == "down");
  if (auto e = require(r, "move", known_move, "\"stay\", \"up\" or \"down\"")) return e;
  if (r["move"] == "stay") return std::nullopt;
  return require(r, "stair", r.contains("stair") && r["stair"].is_string() && !r["stair"].get<std::string>().empty(),
                 "a stair label when move is up or down");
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
  switch (task) {
    case vlm::TASK_FRONTIER_CHOICE: return check_frontier(reply);
    case vlm::TASK_VERIFY: return check_verify(reply);
    case vlm::TASK_ESCAPE_HEADING: return check_escape(reply);
    case vlm::TASK_RESCAN: return check_rescan(reply);
    case vlm::TASK_FLOOR_CHANGE: return check_floor(reply);
    default: return std::string("no schema for an unspecified task");
  }
}

}  // namespace fsnav::vlm_reply
