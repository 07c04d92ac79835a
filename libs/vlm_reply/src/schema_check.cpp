#include "fsnav/vlm_reply/schema_check.hpp"

#include <algorithm>
#include <array>
#include <string_view>

namespace fsnav::vlm_reply {

namespace {

bool has_type(const nlohmann::json& value, std::string_view type) {
  if (type == "object") return value.is_object();
  if (type == "array") return value.is_array();
  if (type == "string") return value.is_string();
  if (type == "boolean") return value.is_boolean();
  if (type == "number") return value.is_number();
  if (type == "integer") return value.is_number_integer() || value.is_number_unsigned();
  return false;
}

constexpr std::array<std::string_view, 10> kKeywords{"type",    "properties", "required", "enum",     "minimum",
                                                     "maximum", "minItems",   "maxItems", "items",    "description"};
constexpr std::array<std::string_view, 6> kTypes{"object", "array", "string", "number", "integer", "boolean"};

}  // namespace

std::optional<std::string> check_schema(const nlohmann::json& schema, const nlohmann::json& value,
                                        const std::string& path) {
  if (schema.contains("type") && !has_type(value, schema["type"].get<std::string>())) {
    return path + ": expected " + schema["type"].get<std::string>() + ", got " + value.type_name();
  }
  if (schema.contains("enum")) {
    const auto& allowed = schema["enum"];
    if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
      return path + ": " + value.dump() + " is not one of " + allowed.dump();
    }
  }
  if (value.is_number()) {
    if (schema.contains("minimum") && value.get<double>() < schema["minimum"].get<double>())
      return path + ": " + value.dump() + " is below the minimum " + schema["minimum"].dump();
    if (schema.contains("maximum") && value.get<double>() > schema["maximum"].get<double>())
      return path + ": " + value.dump() + " is above the maximum " + schema["maximum"].dump();
  }
  if (value.is_array()) {
    if (schema.contains("minItems") && value.size() < schema["minItems"].get<size_t>())
      return path + ": fewer than " + schema["minItems"].dump() + " items";
    if (schema.contains("maxItems") && value.size() > schema["maxItems"].get<size_t>())
      return path + ": more than " + schema["maxItems"].dump() + " items";
    if (schema.contains("items")) {
      for (size_t i = 0; i < value.size(); ++i) {
        if (auto bad = check_schema(schema["items"], value[i], path + "[" + std::to_string(i) + "]")) return bad;
      }
    }
  }
  if (value.is_object()) {
    if (schema.contains("required")) {
      for (const auto& key : schema["required"]) {
        if (!value.contains(key.get<std::string>())) return path + ": missing required \"" + key.get<std::string>() + "\"";
      }
    }
    if (schema.contains("properties")) {
      for (const auto& [key, sub] : schema["properties"].items()) {
        if (value.contains(key)) {
          if (auto bad = check_schema(sub, value[key], path + "." + key)) return bad;
        }
      }
    }
  }
  return std::nullopt;
}

std::optional<std::string> check_schema_is_supported(const nlohmann::json& schema) {
  if (!schema.is_object()) return "a schema must be a JSON object";
  for (const auto& [key, sub] : schema.items()) {
    if (std::find(kKeywords.begin(), kKeywords.end(), key) == kKeywords.end())
      return "unsupported schema keyword \"" + key + "\"";
    if (key == "type" && (!sub.is_string() ||
                          std::find(kTypes.begin(), kTypes.end(), sub.get<std::string>()) == kTypes.end()))
      return "unknown type " + sub.dump();
    if ((key == "minimum" || key == "maximum") && !sub.is_number()) return key + " must be a number";
    if ((key == "minItems" || key == "maxItems") && !sub.is_number_unsigned()) return key + " must be a count";
    if ((key == "required" || key == "enum") && !sub.is_array()) return key + " must be an array";
    if (key == "required") {
      for (const auto& name : sub) {
        if (!name.is_string()) return "required names must be strings";
      }
    }
    if (key == "items") {
      if (auto bad = check_schema_is_supported(sub)) return "items: " + *bad;
    }
    if (key == "properties") {
      if (!sub.is_object()) return "properties must be an object";
      for (const auto& [name, property] : sub.items()) {
        if (auto bad = check_schema_is_supported(property)) return "properties." + name + ": " + *bad;
      }
    }
  }
  return std::nullopt;
}

}  // namespace fsnav::vlm_reply
