// The shared JSON field reader: every class of malformed input is refused with a message
// naming the place (file or file:line), the field's path and the problem.
#include <gtest/gtest.h>

#include <climits>
#include <functional>

#include "fsnav/json_fields/json_fields.hpp"

namespace fsnav::json_fields {
namespace {

using nlohmann::json;

// The message `read` throws; fails the test when it does not throw.
std::string error_of(const std::function<void()>& read) {
  try {
    read();
  } catch (const FieldError& e) {
    return e.what();
  }
  ADD_FAILURE() << "accepted";
  return "";
}

const std::string kWhere = "eps.jsonl:7";

TEST(JsonFields, BadJsonLineNamesThePlace) {
  EXPECT_EQ(error_of([] { parse_object("{\"a\":", kWhere, "an episode"); }).rfind(kWhere + ": not valid JSON (", 0), 0u);
  EXPECT_EQ(error_of([] { parse_object("", kWhere, "an episode"); }).rfind(kWhere + ": not valid JSON (", 0), 0u);
  // A number beyond double's range is refused as the parser refuses it, not thrown past.
  EXPECT_EQ(error_of([] { parse_object(R"({"x": 1e400})", kWhere, "an episode"); }).rfind(kWhere + ": not valid JSON (", 0), 0u);
  EXPECT_EQ(error_of([] { parse_object("[1, 2]", kWhere, "an episode"); }),
            kWhere + ": an episode must be a JSON object, got [1,2]");
  EXPECT_EQ(parse_object(R"({"a": 1})", kWhere, "an episode")["a"], 1);
}

TEST(JsonFields, MissingFieldIsNamedWithItsPath) {
  const json doc = json::parse(R"({"floors": [{"index": 0}, {"elevation_m": 3}]})");
  const Field root(doc, kWhere);
  EXPECT_EQ(error_of([&] { root["name"]; }), kWhere + ": field 'name' is missing");
  EXPECT_EQ(error_of([&] { root["floors"].items()[1]["index"]; }), kWhere + ": field 'floors[1].index' is missing");
  EXPECT_EQ(root["floors"].items()[0]["index"].integer(), 0);
  EXPECT_FALSE(root.optional("name").has_value());
  EXPECT_EQ(root.optional("floors")->path(), "floors");
}

TEST(JsonFields, WrongTypeIsNamedWithTheValue) {
  const json doc = json::parse(R"({"s": 1, "n": "far", "i": 1.5, "b": "yes", "a": {}, "o": [1], "e": "", "c": -1,
                                   "p": [1, "2"], "big": 18446744073709551615})");
  const Field f(doc, kWhere);
  EXPECT_EQ(error_of([&] { f["s"].text(); }), kWhere + ": field 's' must be a string, got 1");
  EXPECT_EQ(error_of([&] { f["e"].non_empty_text(); }), kWhere + ": field 'e' must be a non-empty string, got \"\"");
  EXPECT_EQ(error_of([&] { f["n"].number(); }), kWhere + ": field 'n' must be a number, got \"far\"");
  EXPECT_EQ(error_of([&] { f["i"].integer(); }), kWhere + ": field 'i' must be an integer, got 1.5");
  EXPECT_EQ(error_of([&] { f["big"].integer(); }), kWhere + ": field 'big' must be an integer, got 18446744073709551615");
  EXPECT_EQ(error_of([&] { f["b"].boolean(); }), kWhere + ": field 'b' must be true or false, got \"yes\"");
  EXPECT_EQ(error_of([&] { f["a"].items(); }), kWhere + ": field 'a' must be an array, got {}");
  EXPECT_EQ(error_of([&] { f["o"]["x"]; }), kWhere + ": field 'o' must be a JSON object, got [1]");
  EXPECT_EQ(error_of([&] { f["c"].count(); }), kWhere + ": field 'c' must be a non-negative integer, got -1");
  EXPECT_EQ(error_of([&] { f["i"].unsigned_integer(); }), kWhere + ": field 'i' must be a non-negative integer, got 1.5");
  EXPECT_EQ(error_of([&] { f["p"].numbers(2, "[x, y]"); }), kWhere + ": field 'p' must be [x, y] (2 finite numbers), got [1,\"2\"]");
  EXPECT_EQ(error_of([&] { f["o"].numbers(2, "[x, y]"); }), kWhere + ": field 'o' must be [x, y] (2 finite numbers), got [1]");
  EXPECT_EQ(f["big"].unsigned_integer(), 18446744073709551615ull);
}

TEST(JsonFields, OutOfRangeIsNamedWithTheRange) {
  const json doc = json::parse(R"({"spl": 1.5, "floor": -2, "w": 0, "rule": "nearby"})");
  const Field f(doc, kWhere);
  EXPECT_EQ(error_of([&] { f["spl"].number(0, 1); }), kWhere + ": field 'spl' must lie in [0.0, 1.0], got 1.5");
  EXPECT_EQ(error_of([&] { f["floor"].integer(0, 1000); }), kWhere + ": field 'floor' must lie in [0, 1000], got -2");
  EXPECT_EQ(error_of([&] { f["w"].positive(); }), kWhere + ": field 'w' must be > 0, got 0");
  EXPECT_EQ(error_of([&] { f["rule"].one_of({"a", "b", "c"}); }), kWhere + ": field 'rule' must be \"a\", \"b\" or \"c\", got \"nearby\"");
  EXPECT_EQ(error_of([&] { f["rule"].one_of({"a", "b"}); }), kWhere + ": field 'rule' must be \"a\" or \"b\", got \"nearby\"");
  EXPECT_DOUBLE_EQ(f["spl"].number(0, 2), 1.5);
  EXPECT_EQ(f["floor"].integer(-5, 5), -2);
}

TEST(JsonFields, LongValuesAreShortenedAndFormatRulesUseFail) {
  const json doc{{"list", std::vector<int>(100, 7)}};
  const Field f(doc, "log.json");
  const std::string e = error_of([&] { f["list"].text(); });
  EXPECT_EQ(e.rfind("log.json: field 'list' must be a string, got [7,7,", 0), 0u) << e;
  EXPECT_LT(e.size(), 120u) << e;
  EXPECT_EQ(error_of([&] { f["list"].fail("holds too many"); }), "log.json: field 'list' holds too many");
  EXPECT_EQ(error_of([&] { f.fail("is no log"); }), "log.json: is no log");
}

}  // namespace
}  // namespace fsnav::json_fields
