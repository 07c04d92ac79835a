// fsnav-episodes/1: the one parser the sim and fsnav-eval read episode files with. Every
// malformed line is refused naming file, line and field.
#include <gtest/gtest.h>

#include "support/temp_dir.hpp"
#include "fsnav/episodes/episodes.hpp"

namespace fsnav::episodes {
namespace {

using fsnav::testing::TempDir;
using fsnav::testing::write_text;
using json_fields::FieldError;

const std::string kLine =
    R"({"format":"fsnav-episodes/1","episode_id":"Alpha:0","building":"Alpha","goal_category":"bed","floor":0,)"
    R"("start_m":[1.5,-2.0],"start_yaw_rad":0.25})";

// kLine with `from` replaced by `to`.
std::string edited(const std::string& from, const std::string& to) {
  std::string line = kLine;
  const size_t at = line.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return line.replace(at, from.size(), to);
}

std::string with(const std::string& field_json) { return kLine.substr(0, kLine.size() - 1) + "," + field_json + "}"; }

void expect_rejected(const std::string& line, const std::string& message) {
  try {
    parse_episode_line(line, "eps.jsonl:4");
    ADD_FAILURE() << "accepted " << line;
  } catch (const FieldError& e) {
    EXPECT_EQ(std::string(e.what()), message) << line;
  }
}

TEST(Episodes, ALineRoundTripsAndOldLinesReadWithTheDefaults) {
  Episode e{"b:1", "b", "chair", 1, 2.0, 3.0, 0.5, 4.0, kRuleFootprint, true};
  const Episode back = parse_episode_line(to_json_line(e), "eps.jsonl:1");
  EXPECT_EQ(to_json_line(back), to_json_line(e));
  EXPECT_EQ(back.cross_floor, std::optional<bool>(true));
  EXPECT_EQ(back.success_rule, kRuleFootprint);
  const Episode old = parse_episode_line(kLine, "eps.jsonl:2");  // before success_rule, cross_floor, geodesic_m
  EXPECT_EQ(old.episode_id, "Alpha:0");
  EXPECT_DOUBLE_EQ(old.start_x, 1.5);
  EXPECT_DOUBLE_EQ(old.start_y, -2.0);
  EXPECT_DOUBLE_EQ(old.start_yaw, 0.25);
  EXPECT_EQ(old.success_rule, kRuleViewPoint);
  EXPECT_FALSE(old.cross_floor.has_value());
  EXPECT_EQ(old.geodesic_m, 0.0);
}

TEST(Episodes, BadJsonLine) {
  try {
    parse_episode_line("{not json", "eps.jsonl:4");
    ADD_FAILURE() << "accepted";
  } catch (const FieldError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("eps.jsonl:4: not valid JSON (", 0), 0u) << e.what();
  }
  expect_rejected("[1]", "eps.jsonl:4: an episode must be a JSON object, got [1]");
}

TEST(Episodes, MissingField) {
  expect_rejected(edited(R"(,"start_yaw_rad":0.25)", ""), "eps.jsonl:4: field 'start_yaw_rad' is missing");
  expect_rejected(edited(R"("episode_id":"Alpha:0",)", ""), "eps.jsonl:4: field 'episode_id' is missing");
  expect_rejected(edited(R"("floor":0,)", ""), "eps.jsonl:4: field 'floor' is missing");
}

TEST(Episodes, WrongType) {
  expect_rejected(edited("[1.5,-2.0]", "[1.5]"), "eps.jsonl:4: field 'start_m' must be [x, y] in metres (2 finite numbers), got [1.5]");
  expect_rejected(edited("[1.5,-2.0]", R"([1.5,"-2"])"),
                  "eps.jsonl:4: field 'start_m' must be [x, y] in metres (2 finite numbers), got [1.5,\"-2\"]");
  expect_rejected(edited(R"("floor":0)", R"("floor":0.5)"), "eps.jsonl:4: field 'floor' must be an integer, got 0.5");
  expect_rejected(edited(R"("bed")", R"("")"), "eps.jsonl:4: field 'goal_category' must be a non-empty string, got \"\"");
  expect_rejected(with(R"("cross_floor":"yes")"), "eps.jsonl:4: field 'cross_floor' must be true or false, got \"yes\"");
  expect_rejected(with(R"("geodesic_m":"far")"), "eps.jsonl:4: field 'geodesic_m' must be a number, got \"far\"");
  expect_rejected(with(R"("success_rule":1)"), "eps.jsonl:4: field 'success_rule' must be a string, got 1");
}

TEST(Episodes, OutOfRange) {
  expect_rejected(edited(R"("floor":0)", R"("floor":-1)"), "eps.jsonl:4: field 'floor' must lie in [0, 2147483647], got -1");
  expect_rejected(edited("fsnav-episodes/1", "fsnav-episodes/9"),
                  "eps.jsonl:4: field 'format' must be \"fsnav-episodes/1\", got \"fsnav-episodes/9\"");
  expect_rejected(with(R"("success_rule":"within_a_metre")"),
                  "eps.jsonl:4: field 'success_rule' must be \"habitat_view_point\" or \"semexp_footprint\", got \"within_a_metre\"");
  expect_rejected(edited(R"("bed")", R"("unicorn")"), "eps.jsonl:4: field 'goal_category' must be a known category, got \"unicorn\"");
}

TEST(Episodes, AFileIsReadLineByLineNamingTheLine) {
  TempDir dir("episodes");
  const std::string path = dir.file("eps.jsonl");
  write_text(path, kLine + "\n\n" + edited("Alpha:0", "Alpha:1") + "\n");
  std::vector<std::string> places;
  for_each_episode(path, [&](Episode, const std::string& where) { places.push_back(where); });
  EXPECT_EQ(places, (std::vector<std::string>{path + ":1", path + ":3"}));
  EXPECT_EQ(read_episodes(path).at(1).episode_id, "Alpha:1");
  const auto error_of = [](const std::string& file) -> std::string {
    try {
      read_episodes(file);
    } catch (const FieldError& e) {
      return e.what();
    }
    return "accepted";
  };
  write_text(path, kLine + "\n" + kLine + "\n");
  EXPECT_EQ(error_of(path), path + ":2: field 'episode_id' repeats \"Alpha:0\"");
  write_text(path, kLine + "\n{\n");
  EXPECT_EQ(error_of(path).rfind(path + ":2: not valid JSON", 0), 0u);
  EXPECT_EQ(error_of(dir.file("none.jsonl")), dir.file("none.jsonl") + ": cannot be read");
}

}  // namespace
}  // namespace fsnav::episodes
