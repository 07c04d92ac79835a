#include "fsnav/vlm_reply/parser.hpp"

#include <cctype>

namespace fsnav::vlm_reply {

namespace {

std::string_view trim(std::string_view text) {
  size_t begin = 0;
  size_t end = text.size();
  while (begin < end && std::isspace(static_cast<unsigned char>(text[begin]))) ++begin;
  while (end > begin && std::isspace(static_cast<unsigned char>(text[end - 1]))) --end;
  return text.substr(begin, end - begin);
}

// The body of the first ``` fence: after the opening fence's line (its language tag),
// up to the closing fence. Empty optional-like result signals "no fence".
struct Fence {
  bool found = false;
  bool terminated = false;
  std::string_view body;
};

Fence first_fence(std::string_view text) {
  Fence fence;
  const size_t open = text.find("```");
  if (open == std::string_view::npos) return fence;
  fence.found = true;
  size_t body_start = open + 3;
  const size_t line_end = text.find('\n', body_start);
  // A tag such as "json" runs to the end of the opening line; "```{...}```" has none.
  if (line_end != std::string_view::npos && trim(text.substr(body_start, line_end - body_start)).find('{') ==
                                                std::string_view::npos) {
    body_start = line_end + 1;
  }
  const size_t close = text.find("```", body_start);
  if (close == std::string_view::npos) return fence;
  fence.terminated = true;
  fence.body = text.substr(body_start, close - body_start);
  return fence;
}

// The first balanced {...} span, honouring JSON strings and escapes; also reports the
// deepest nesting seen, so pathological input is refused before the recursive parser.
struct Span {
  bool opened = false;
  bool found = false;
  std::string_view text;
  int depth = 0;
};

Span first_object(std::string_view text) {
  Span span;
  const size_t start = text.find('{');
  if (start == std::string_view::npos) return span;
  span.opened = true;
  int depth = 0;
  bool in_string = false;
  bool escaped = false;
  for (size_t i = start; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '{' || c == '[') {
      ++depth;
      span.depth = std::max(span.depth, depth);
    } else if (c == '}' || c == ']') {
      if (--depth == 0) {
        span.found = c == '}';
        span.text = text.substr(start, i - start + 1);
        return span;
      }
    }
  }
  return span;
}

const char* type_name(const nlohmann::json& value) { return value.type_name(); }

}  // namespace

Expected<nlohmann::json, std::string> parse_reply(std::string_view text) {
  if (text.size() > kMaxReplyBytes) {
    return unexpected("reply of " + std::to_string(text.size()) + " bytes exceeds the limit of " +
                      std::to_string(kMaxReplyBytes));
  }
  std::string_view candidate = trim(text);
  if (candidate.empty()) return unexpected(std::string("empty reply"));

  const Fence fence = first_fence(candidate);
  if (fence.found && !fence.terminated) return unexpected(std::string("unterminated ``` code fence"));
  if (fence.found) candidate = trim(fence.body);

  const Span span = first_object(candidate);
  if (!span.opened) return unexpected(std::string("no JSON object in the reply"));
  if (!span.found) return unexpected(std::string("unbalanced braces: the JSON object is cut off"));
  if (span.depth > kMaxReplyDepth) {
    return unexpected("JSON nesting deeper than " + std::to_string(kMaxReplyDepth) + " levels");
  }
  nlohmann::json parsed = nlohmann::json::parse(span.text, nullptr, /*allow_exceptions=*/false);
  if (parsed.is_discarded()) return unexpected(std::string("the {...} in the reply is not valid JSON"));
  if (!parsed.is_object()) return unexpected(std::string("reply is a JSON ") + type_name(parsed) + ", not an object");
  return parsed;
}

}  // namespace fsnav::vlm_reply
