#pragma once
// Model text → one JSON object. Real models wrap JSON in ```json fences or surround it
// with prose; anything that does not hold exactly one recognisable object is rejected
// with a message that says why.
#include <nlohmann/json.hpp>

#include <string>
#include <string_view>

#include "fsnav/common/expected.hpp"

namespace fsnav::vlm_reply {

// Replies longer than this are rejected before parsing (no model reply is this long).
inline constexpr size_t kMaxReplyBytes = 256 * 1024;
// Deeper nesting is rejected before parsing: the JSON parser recurses per level.
inline constexpr int kMaxReplyDepth = 32;

// Accepts: a bare object; an object inside the first ``` fence (optionally tagged
// "json"); or the first balanced {...} in surrounding prose. Returns the object, or an
// error naming the problem (empty, too long, unterminated fence, no object, not JSON,
// too deep, not an object).
Expected<nlohmann::json, std::string> parse_reply(std::string_view text);

}  // namespace fsnav::vlm_reply
