#include <gtest/gtest.h>

#include "fsnav/common/config.hpp"

namespace {

fsnav::Config sample() {
  return fsnav::Config::parse(
      "budget:\n  calls: 20\n  images: 'many'\n  ratio: 1.5\nbackend: sim\nenabled: yes\nlist: [1, 2]\n",
      "config/test.yaml");
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const fsnav::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Config, ReadsTypedValuesThroughDottedKeys) {
  auto config = sample();
  EXPECT_EQ(config.get_int("budget.calls", 0, 100), 20);
  EXPECT_DOUBLE_EQ(config.get_double("budget.ratio", 0, 2), 1.5);
  EXPECT_EQ(config.get_one_of("backend", {"sim", "openai"}), "sim");
  EXPECT_TRUE(config.get_bool("enabled"));
  EXPECT_EQ(config.section("budget").get_int("calls", 0, 100), 20);
  EXPECT_EQ(config.get_int("budget.absent", 0, 10, 7), 7);
}

TEST(Config, MissingKeyNamesFileKeyAndExpectation) {
  EXPECT_EQ(error_of([] { sample().get_int("budget.gate", 0, 50); }),
            "config/test.yaml: missing key 'budget.gate' (expected an integer in [0, 50])");
}

TEST(Config, WrongTypeNamesTheValue) {
  EXPECT_EQ(error_of([] { sample().get_int("budget.images", 0, 10); }),
            "config/test.yaml: key 'budget.images' = 'many': expected an integer");
  EXPECT_EQ(error_of([] { sample().get_bool("budget.calls"); }),
            "config/test.yaml: key 'budget.calls' = '20': expected true or false");
}

TEST(Config, OutOfRangeNamesTheAllowedRange) {
  EXPECT_EQ(error_of([] { sample().get_int("budget.calls", 0, 10); }),
            "config/test.yaml: key 'budget.calls' = '20': allowed range is [0, 10]");
  EXPECT_EQ(error_of([] { sample().section("budget").get_double("ratio", 0, 1); }),
            "config/test.yaml: key 'budget.ratio' = '1.5': allowed range is [0, 1]");
  EXPECT_EQ(error_of([] { sample().get_int32("budget.calls", 0, 10); }),
            "config/test.yaml: key 'budget.calls' = '20': allowed range is [0, 10]");
  EXPECT_EQ(sample().get_int32("budget.calls", 0, 100), 20);
}

TEST(Config, EnumListsAllowedValues) {
  EXPECT_EQ(error_of([] { sample().get_one_of("backend", {"openai", "replay"}); }),
            "config/test.yaml: key 'backend' = 'sim': allowed values are openai, replay");
}

TEST(Config, UnknownKeyIsReported) {
  EXPECT_EQ(error_of([] { sample().expect_only({"budget", "backend", "enabled"}); }),
            "config/test.yaml: unknown key 'list' (allowed keys: budget, backend, enabled)");
}

TEST(Config, InvalidYamlAndMissingFile) {
  EXPECT_NE(error_of([] { fsnav::Config::parse("a: [1, 2", "bad.yaml"); }).find("bad.yaml: not valid YAML"),
            std::string::npos);
  EXPECT_EQ(error_of([] { fsnav::Config::load("/nonexistent/x.yaml"); }),
            "/nonexistent/x.yaml: cannot open the configuration file");
  EXPECT_EQ(error_of([] { fsnav::Config::parse("- 1\n- 2\n", "list.yaml"); }),
            "list.yaml: the top level must be a mapping of keys to values");
}

}  // namespace
