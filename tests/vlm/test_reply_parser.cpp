#include <gtest/gtest.h>

#include "fsnav/vlm_reply/parser.hpp"
#include "fsnav/vlm_reply/schemas.hpp"

using namespace fsnav::vlm;
using namespace fsnav::vlm_reply;

namespace {
std::string error_of(std::string_view text) {
  auto parsed = parse_reply(text);
  return parsed ? "parsed" : parsed.error();
}
}  // namespace

TEST(ReplyParser, BareObject) {
  auto parsed = parse_reply(R"({"decision":"commit","choice":"B","reason":"bedroom"})");
  ASSERT_TRUE(parsed);
  EXPECT_EQ((*parsed)["choice"], "B");
}

TEST(ReplyParser, JsonFenceWithTagAndWithout) {
  auto tagged = parse_reply("Here you go:\n```json\n{\"is_target\": true, \"confidence\": 0.8}\n```\nDone.");
  ASSERT_TRUE(tagged);
  EXPECT_EQ((*tagged)["confidence"], 0.8);
  auto untagged = parse_reply("```\n{\"found\": false}\n```");
  ASSERT_TRUE(untagged);
  auto inline_fence = parse_reply("```{\"found\": false}```");
  ASSERT_TRUE(inline_fence);
}

TEST(ReplyParser, ObjectInProseWithBracesInStrings) {
  auto parsed = parse_reply("I choose this: {\"heading_deg\": 90, \"reason\": \"a {door} \\\"left\\\"\"} ok?");
  ASSERT_TRUE(parsed);
  EXPECT_EQ((*parsed)["heading_deg"], 90);
  EXPECT_EQ((*parsed)["reason"], "a {door} \"left\"");
}

TEST(ReplyParser, RejectsEachMalformedShapeWithAReason) {
  EXPECT_EQ(error_of(""), "empty reply");
  EXPECT_EQ(error_of("  \n "), "empty reply");
  EXPECT_EQ(error_of("I think B is the best choice."), "no JSON object in the reply");
  EXPECT_EQ(error_of("```json\n{\"found\": true"), "unterminated ``` code fence");
  EXPECT_EQ(error_of("{\"change\": true, \"floor\": 1"), "unbalanced braces: the JSON object is cut off");
  EXPECT_EQ(error_of("{'change': true}"), "the {...} in the reply is not valid JSON");
  EXPECT_EQ(error_of("```\n[1, 2]\n```"), "no JSON object in the reply");
  EXPECT_NE(error_of(std::string(kMaxReplyBytes + 1, ' ')).find("exceeds the limit"), std::string::npos);
  std::string deep = "{\"a\":" + std::string(100, '[') + std::string(100, ']') + "}";
  EXPECT_NE(error_of(deep).find("nesting deeper"), std::string::npos);
}

TEST(ReplySchemas, AcceptTheDocumentedExamples) {
  auto ok = [](Task task, const char* text) { return !check_task_reply(task, nlohmann::json::parse(text)); };
  EXPECT_TRUE(ok(TASK_FRONTIER_CHOICE, R"({"decision":"commit","choice":"B","reason":"..."})"));
  EXPECT_TRUE(ok(TASK_FRONTIER_CHOICE, R"({"decision":"request_images","candidates":["B","C"]})"));
  EXPECT_TRUE(ok(TASK_FRONTIER_CHOICE, R"({"decision":"no_preference"})"));
  EXPECT_TRUE(ok(TASK_VERIFY, R"({"is_target": true, "confidence": 0.8})"));
  EXPECT_TRUE(ok(TASK_ESCAPE_HEADING, R"({"heading_deg": 90, "reason": "..."})"));
  EXPECT_TRUE(ok(TASK_RESCAN, R"({"found": true, "view": 3, "reason": "..."})"));
  EXPECT_TRUE(ok(TASK_FLOOR_CHANGE, R"({"move": "up", "stair": "S1"})"));
  EXPECT_TRUE(ok(TASK_FLOOR_CHANGE, R"({"move": "stay"})"));
}

TEST(ReplySchemas, RejectWrongShapesNamingTheField) {
  auto error = [](Task task, const char* text) {
    return check_task_reply(task, nlohmann::json::parse(text)).value_or("accepted");
  };
  // The schema's rules, as check_schema names them ...
  EXPECT_EQ(error(TASK_FRONTIER_CHOICE, R"({"decision":"request_images","candidates":["A","B","C"]})"),
            "$.candidates: more than 2 items");
  EXPECT_EQ(error(TASK_FRONTIER_CHOICE, R"({"decision":"maybe"})"),
            "$.decision: \"maybe\" is not one of [\"commit\",\"request_images\",\"no_preference\"]");
  EXPECT_EQ(error(TASK_VERIFY, R"({"is_target": "yes", "confidence": 0.8})"), "$.is_target: expected boolean, got string");
  EXPECT_EQ(error(TASK_VERIFY, R"({"is_target": true, "confidence": 1.5})"), "$.confidence: 1.5 is above the maximum 1");
  EXPECT_EQ(error(TASK_ESCAPE_HEADING, R"({"heading_deg": 270})"), "$.heading_deg: 270 is above the maximum 180");
  EXPECT_EQ(error(TASK_FLOOR_CHANGE, R"({"move": "sideways"})"),
            "$.move: \"sideways\" is not one of [\"stay\",\"up\",\"down\"]");
  EXPECT_EQ(error(TASK_RESCAN, R"({"found": true, "view": 2, "reason": 5})"), "$.reason: expected string, got number");
  // ... and those a schema of the subset cannot state.
  EXPECT_EQ(error(TASK_FRONTIER_CHOICE, R"({"decision":"commit"})"),
            "missing \"choice\" (required when decision is \"commit\")");
  EXPECT_EQ(error(TASK_FRONTIER_CHOICE, R"({"decision":"commit","choice":""})"),
            "\"choice\" must be a non-empty candidate label");
  EXPECT_EQ(error(TASK_FRONTIER_CHOICE, R"({"decision":"request_images"})"),
            "missing \"candidates\" (required when decision is \"request_images\")");
  EXPECT_EQ(error(TASK_RESCAN, R"({"found": true})"), "missing \"view\" (required when found is true)");
  EXPECT_EQ(error(TASK_FLOOR_CHANGE, R"({"move": "down"})"),
            "missing \"stair\" (required when move is \"up\" or \"down\")");
  EXPECT_EQ(error(TASK_FLOOR_CHANGE, R"({"move": "up", "stair": ""})"), "\"stair\" must be a non-empty stair label");
}

TEST(ReplySchemas, EverySchemaIsValidJson) {
  for (Task task : {TASK_FRONTIER_CHOICE, TASK_VERIFY, TASK_ESCAPE_HEADING, TASK_RESCAN, TASK_FLOOR_CHANGE}) {
    const auto schema = nlohmann::json::parse(reply_schema(task), nullptr, false);
    ASSERT_TRUE(schema.is_object()) << task_name(task);
    EXPECT_EQ(schema["type"], "object");
  }
}
