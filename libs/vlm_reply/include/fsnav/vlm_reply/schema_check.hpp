#pragma once
// The subset of JSON Schema that the skills' reply schemas use: type (object, array,
// string, number, integer, boolean), properties, required, enum, minimum, maximum,
// minItems, maxItems, items. Enough to reject a reply the loops could not act on.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace fsnav::vlm_reply {

// nullopt when `value` satisfies `schema`, else the first violation with its JSON path.
std::optional<std::string> check_schema(const nlohmann::json& schema, const nlohmann::json& value,
                                        const std::string& path = "$");

// nullopt when `schema` uses only the supported keywords and is an object schema.
std::optional<std::string> check_schema_is_supported(const nlohmann::json& schema);

}  // namespace fsnav::vlm_reply
