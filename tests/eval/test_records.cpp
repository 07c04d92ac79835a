// Results lines: round trip, every kind of malformed line rejected with its file and line,
// torn tails, duplicates, merge.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>

#include "eval_fixtures.hpp"
#include "fsnav/eval/results_file.hpp"
#include "temp_dir.hpp"

namespace fsnav::eval {
namespace {

using testing::finished;
using testing::read_text;
using testing::TempDir;
using testing::write_text;

const std::string kGood =
    R"({"episode_id":"B:1","arm":"full","benchmark":"hm3d-like","building":"B","goal":"bed","seed":7,"wall_s":1.5,)"
    R"("success":false,"spl":0,"steps":500,"path_length_m":30.5,"geodesic_m":4,"failure_class":"step_out",)"
    R"("calls":3,"image_calls":1,"think_s":9.5,"gate_calls":4,"gate_vetoes":1,"gate_fail_open":0,"floor_calls":0,)"
    R"("rescans_fired":1,"rescans_yielding":0,"triggers":5,"fallbacks":1})";

std::string with(const std::string& from, const std::string& to) {
  std::string line = kGood;
  const size_t at = line.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return line.replace(at, from.size(), to);
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from << " in " << text;
  return at == std::string::npos ? text : text.replace(at, from.size(), to);
}

void expect_rejected(const std::string& line, const std::string& needle) {
  try {
    parse_record(line, "r.jsonl:4");
    ADD_FAILURE() << "accepted: " << line;
  } catch (const RecordError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("r.jsonl:4"), std::string::npos) << message;
    EXPECT_NE(message.find(needle), std::string::npos) << message;
  }
}

TEST(EvalRecords, RoundTrip) {
  const EpisodeRecord r = parse_record(kGood, "x");
  EXPECT_EQ(r.key(), "full/B:1");
  EXPECT_EQ(r.failure, FailureClass::StepOut);
  EXPECT_EQ(r.counters.calls, 3);
  EXPECT_EQ(r.counters.think_s, 9.5);
  EXPECT_EQ(r.seed, 7u);
  EXPECT_EQ(to_json_line(parse_record(to_json_line(r), "y")), to_json_line(r));
  EXPECT_TRUE(r.counters.fallback_causes.empty()) << "a line without causes (an older file) reads as none";
}

TEST(EvalRecords, FallbackCausesRoundTripAndMustAddUp) {
  const std::string line = with(R"("fallbacks":1})", R"("fallbacks":3,"fallback_causes":{"budget":2,"timeout":1}})");
  const EpisodeRecord r = parse_record(line, "x");
  EXPECT_EQ(r.counters.fallbacks, 3);
  EXPECT_EQ(r.counters.fallback_causes, (std::map<std::string, long>{{"budget", 2}, {"timeout", 1}}));
  EXPECT_EQ(to_json_line(parse_record(to_json_line(r), "y")), to_json_line(r));

  expect_rejected(with(R"("fallbacks":1})", R"("fallbacks":1,"fallback_causes":{"budget":2}})"),
                  "'fallback_causes' sums to 2 but fallbacks is 1");
  expect_rejected(with(R"("fallbacks":1})", R"("fallbacks":1,"fallback_causes":{"bored":1}})"), "unknown cause \"bored\"");
  expect_rejected(with(R"("fallbacks":1})", R"("fallbacks":1,"fallback_causes":{"none":1}})"), "unknown cause \"none\"");
  expect_rejected(with(R"("fallbacks":1})", R"("fallbacks":0,"fallback_causes":{"budget":0}})"), "positive integer");
  expect_rejected(with(R"("fallbacks":1})", R"("fallbacks":1,"fallback_causes":["budget"]})"), "must be an object");
}

TEST(EvalRecords, TheRecallAuditRoundTripsAndCannotSeeMoreThanItRecalled) {
  const std::string line =
      with(R"("fallbacks":1})", R"("fallbacks":1,"recalled_views":12,"recalled_views_in_sight":5})");
  const EpisodeRecord r = parse_record(line, "x");
  EXPECT_EQ(r.counters.recalled_views, 12);
  EXPECT_EQ(r.counters.recalled_views_in_sight, 5);
  EXPECT_EQ(to_json_line(parse_record(to_json_line(r), "y")), to_json_line(r));
  EXPECT_EQ(parse_record(kGood, "x").counters.recalled_views, 0) << "a line without it (an older file) reads 0";
  expect_rejected(with(R"("fallbacks":1})", R"("fallbacks":1,"recalled_views":2,"recalled_views_in_sight":3})"),
                  "exceeds recalled_views (2)");
}

const std::string kEnd = R"(,"dts_m":1.25,"end_pose":[3.5,-2,1.5],"end_floor":1,"goal_distance_m":1.4})";

TEST(EvalRecords, EndStateAndRuleRoundTrip) {
  const std::string line = replaced(
      with(R"("fallbacks":1})", R"("fallbacks":1,"success_rule":"semexp_footprint")" + kEnd), "step_out", "near_miss");
  const EpisodeRecord r = parse_record(line, "x");
  EXPECT_EQ(r.failure, FailureClass::NearMiss);
  EXPECT_EQ(r.success_rule, "semexp_footprint");
  ASSERT_TRUE(r.end);
  EXPECT_EQ(r.end->dts_m, 1.25);
  EXPECT_EQ(r.end->pose, (std::array<double, 3>{3.5, -2, 1.5}));
  EXPECT_EQ(r.end->floor, 1);
  EXPECT_EQ(r.end->goal_distance_m, 1.4);
  EXPECT_EQ(to_json_line(parse_record(to_json_line(r), "y")), to_json_line(r));
  // A floor without a goal box: null, read back as infinitely far.
  const EpisodeRecord none =
      parse_record(replaced(with(R"("fallbacks":1})", R"("fallbacks":1)" + kEnd), "1.4}", "null}"), "x");
  ASSERT_TRUE(none.end);
  EXPECT_TRUE(std::isinf(none.end->goal_distance_m));
  EXPECT_NE(to_json_line(none).find(R"("goal_distance_m":null)"), std::string::npos) << to_json_line(none);
}

TEST(EvalRecords, OlderLinesWithoutEndStateOrRuleStillLoad) {
  const EpisodeRecord r = parse_record(kGood, "x");
  EXPECT_FALSE(r.end);
  EXPECT_EQ(r.success_rule, "");
  EXPECT_EQ(to_json_line(r).find("dts_m"), std::string::npos);
  EXPECT_EQ(to_json_line(r).find("success_rule"), std::string::npos);
}

TEST(EvalRecords, CrossFloorRoundTripsAndIsRefusedWhenNotABoolean) {
  EXPECT_FALSE(parse_record(kGood, "x").cross_floor.has_value());
  EXPECT_EQ(to_json_line(parse_record(kGood, "x")).find("cross_floor"), std::string::npos);
  const std::string line = with(R"("seed":7,)", R"("seed":7,"cross_floor":true,)");
  const EpisodeRecord r = parse_record(line, "x");
  ASSERT_TRUE(r.cross_floor.has_value());
  EXPECT_TRUE(*r.cross_floor);
  EXPECT_EQ(parse_record(to_json_line(r), "y").cross_floor, std::optional<bool>(true));
  expect_rejected(with(R"("seed":7,)", R"("seed":7,"cross_floor":"yes",)"), "'cross_floor'");
}

TEST(EvalRecords, MalformedEndStateOrRuleNamesTheField) {
  auto end = [](const std::string& from, const std::string& to) {
    return with(R"("fallbacks":1})", R"("fallbacks":1)" + replaced(kEnd, from, to));
  };
  expect_rejected(end(R"("dts_m":1.25)", R"("dts_m":"far")"), "'dts_m' must be a number");
  expect_rejected(end(R"("dts_m":1.25)", R"("dts_m":-1)"), "'dts_m' must lie in");
  expect_rejected(end("[3.5,-2,1.5]", "[3.5,-2]"), "'end_pose' must be [x, y, yaw]");
  expect_rejected(end("[3.5,-2,1.5]", R"([3.5,"-2",1.5])"), "'end_pose' must be [x, y, yaw]");
  expect_rejected(end("[3.5,-2,1.5]", R"({"x":3.5})"), "'end_pose'");
  expect_rejected(end(R"("end_floor":1)", R"("end_floor":1.5)"), "'end_floor' must be a non-negative integer");
  expect_rejected(end(R"("end_floor":1)", R"("end_floor":-1)"), "'end_floor'");
  expect_rejected(end(R"("goal_distance_m":1.4)", R"("goal_distance_m":[1.4])"), "'goal_distance_m' must be a number");
  // Whole or not at all.
  expect_rejected(end(R"(,"end_floor":1)", ""), "'end_floor' is missing");
  expect_rejected(end(R"("dts_m":1.25,)", ""), "'dts_m' is missing");
  // On success the distance to success is 0.
  const std::string success = replaced(replaced(with(R"("success":false,"spl":0)", R"("success":true,"spl":0.5)"),
                                                 "step_out", "none"),
                                        R"("fallbacks":1})", R"("fallbacks":1)" + kEnd);
  expect_rejected(success, "'dts_m' must be 0 for a successful episode");
  expect_rejected(with(R"("seed":7,)", R"("seed":7,"success_rule":"nearby",)"), "'success_rule' must be");
  expect_rejected(with(R"("seed":7,)", R"("seed":7,"success_rule":1,)"), "'success_rule' must be a string");
}

TEST(EvalRecords, ErrorLineRoundTrip) {
  EpisodeRecord r = testing::errored("B:2", "one_shot");
  const EpisodeRecord back = parse_record(to_json_line(r), "x");
  EXPECT_FALSE(back.ok());
  EXPECT_EQ(back.error, "timeout");
}

TEST(EvalRecords, MalformedLinesNameLineAndField) {
  expect_rejected("{\"episode_id\": ", "not valid JSON");
  expect_rejected("[1, 2]", "JSON object");
  expect_rejected(with(R"("arm":"full",)", ""), "'arm' is missing");
  expect_rejected(with(R"("steps":500)", R"("steps":"500")"), "'steps'");
  expect_rejected(with(R"("steps":500)", R"("steps":-1)"), "'steps'");
  expect_rejected(with(R"("spl":0)", R"("spl":1.5)"), "'spl'");
  expect_rejected(with(R"("success":false)", R"("success":"no")"), "'success'");
  expect_rejected(with(R"("step_out")", R"("lost")"), "'failure_class'");
  expect_rejected(with(R"("success":false)", R"("success":true)"), "'failure_class'");
  expect_rejected(with(R"("image_calls":1)", R"("image_calls":4)"), "'image_calls' exceeds calls");
  expect_rejected(with(R"("gate_vetoes":1)", R"("gate_vetoes":9)"), "'gate_vetoes'");
  expect_rejected(with(R"("rescans_yielding":0)", R"("rescans_yielding":2)"), "'rescans_yielding'");
  expect_rejected(with(R"("episode_id":"B:1")", R"("episode_id":"")"), "'episode_id' is empty");
  expect_rejected(with(R"("spl":0,)", R"("spl":0.3,)"), "'spl' must be 0");
  expect_rejected(R"({"episode_id":"B","arm":"full","error":""})", "'error' is empty");
}

TEST(EvalRecords, MalformedLineInAFileNamesItsLineNumber) {
  TempDir dir;
  const std::string path = dir.file("r.jsonl");
  write_text(path, kGood + "\n" + with("B:1", "B:2") + "\n" + "garbage\n");
  try {
    load_results(path);
    FAIL() << "accepted a file with a garbage line";
  } catch (const RecordError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":3"), std::string::npos) << e.what();
  }
  write_text(path, kGood + "\n\n");
  EXPECT_THROW(load_results(path), RecordError);  // empty line
}

TEST(EvalRecords, DuplicateNamesBothLines) {
  TempDir dir;
  const std::string path = dir.file("r.jsonl");
  write_text(path, kGood + "\n" + with("B:1", "B:2") + "\n" + kGood + "\n");
  try {
    load_results(path);
    FAIL();
  } catch (const RecordError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path + ":3"), std::string::npos) << message;
    EXPECT_NE(message.find(path + ":1"), std::string::npos) << message;
  }
}

TEST(EvalRecords, TornTailIsCutOnlyWhenTolerated) {
  TempDir dir;
  const std::string path = dir.file("r.jsonl");
  const std::string complete = kGood + "\n";
  write_text(path, complete + kGood.substr(0, 40));
  EXPECT_THROW(load_results(path, TornTail::Reject), RecordError);
  const LoadedResults loaded = load_results(path, TornTail::Tolerate);
  EXPECT_TRUE(loaded.torn_tail);
  EXPECT_EQ(loaded.records.size(), 1u);
  EXPECT_EQ(loaded.complete_bytes, static_cast<long long>(complete.size()));
  {
    ResultsWriter writer(path, loaded.complete_bytes);
    writer.write(parse_record(with("B:1", "B:9"), "x"));
  }
  const LoadedResults after = load_results(path);
  ASSERT_EQ(after.records.size(), 2u);
  EXPECT_EQ(after.records[1].episode_id, "B:9");
}

TEST(EvalRecords, MergeOrdersAndRejectsDuplicatesAcrossFiles) {
  TempDir dir;
  write_results(dir.file("a.jsonl"), {finished("e2", "full", FailureClass::None, 0.5), finished("e1", "full", FailureClass::StepOut)});
  write_results(dir.file("b.jsonl"), {finished("e1", "one_shot", FailureClass::None, 0.4)});
  const auto merged = merge_results({dir.file("a.jsonl"), dir.file("b.jsonl")});
  ASSERT_EQ(merged.size(), 3u);
  EXPECT_EQ(merged[0].key(), "full/e1");
  EXPECT_EQ(merged[1].key(), "one_shot/e1");
  EXPECT_EQ(merged[2].key(), "full/e2");
  write_results(dir.file("c.jsonl"), {finished("e1", "one_shot", FailureClass::None, 0.4)});
  try {
    merge_results({dir.file("b.jsonl"), dir.file("c.jsonl")});
    FAIL();
  } catch (const RecordError& e) {
    EXPECT_NE(std::string(e.what()).find("b.jsonl:1"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("c.jsonl:1"), std::string::npos) << e.what();
  }
  EXPECT_THROW(merge_results({dir.file("missing.jsonl")}), RecordError);
}

}  // namespace
}  // namespace fsnav::eval
