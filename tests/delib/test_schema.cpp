#include <gtest/gtest.h>

#include "fsnav/vlm_reply/schema_check.hpp"

using fsnav::vlm_reply::check_schema;
using fsnav::vlm_reply::check_schema_is_supported;
using nlohmann::json;

namespace {

const json kFrontierSchema = json::parse(R"({"type":"object","required":["decision"],
  "properties":{"decision":{"type":"string","enum":["commit","request_images"]},
                "candidates":{"type":"array","items":{"type":"string"},"minItems":1,"maxItems":2},
                "heading":{"type":"number","minimum":-180,"maximum":180}}})");

TEST(SchemaCheck, AcceptsAConformingReply) {
  EXPECT_FALSE(check_schema(kFrontierSchema, json::parse(R"({"decision":"request_images","candidates":["A","B"]})")));
}

TEST(SchemaCheck, NamesEachKindOfViolation) {
  EXPECT_NE(check_schema(kFrontierSchema, json::parse(R"({"choice":"A"})"))->find("missing required \"decision\""),
            std::string::npos);
  EXPECT_NE(check_schema(kFrontierSchema, json::parse(R"({"decision":"maybe"})"))->find("$.decision"), std::string::npos);
  EXPECT_NE(check_schema(kFrontierSchema, json::parse(R"({"decision":"commit","candidates":["A","B","C"]})"))
                ->find("more than 2"),
            std::string::npos);
  EXPECT_NE(check_schema(kFrontierSchema, json::parse(R"({"decision":"commit","candidates":[1]})"))
                ->find("$.candidates[0]"),
            std::string::npos);
  EXPECT_NE(check_schema(kFrontierSchema, json::parse(R"({"decision":"commit","heading":270})"))->find("maximum"),
            std::string::npos);
  EXPECT_NE(check_schema(kFrontierSchema, json::parse(R"(["decision"])"))->find("expected object"), std::string::npos);
}

TEST(SchemaCheck, IntegerIsStricterThanNumber) {
  const json schema = json::parse(R"({"type":"integer"})");
  EXPECT_FALSE(check_schema(schema, json(3)));
  EXPECT_TRUE(check_schema(schema, json(2.5)));
}

TEST(SchemaCheck, RejectsUnsupportedSchemas) {
  EXPECT_TRUE(check_schema_is_supported(json::parse(R"({"type":"object","oneOf":[]})")));
  EXPECT_TRUE(check_schema_is_supported(json::parse(R"({"type":"thing"})")));
  EXPECT_TRUE(check_schema_is_supported(json::parse(R"({"type":"object","required":"decision"})")));
  EXPECT_TRUE(check_schema_is_supported(json::parse(R"({"properties":{"a":{"minimum":"low"}}})")));
  EXPECT_FALSE(check_schema_is_supported(kFrontierSchema));
}

}  // namespace
