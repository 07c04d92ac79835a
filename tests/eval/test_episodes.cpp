// Episode files, the seeded subset and shards.
#include <gtest/gtest.h>

#include <set>

#include "fsnav/eval/episodes.hpp"
#include "temp_dir.hpp"

namespace fsnav::eval {
namespace {

using testing::TempDir;
using testing::write_text;

std::string episode_line(int i, const std::string& building = "Alpha") {
  return R"({"format":"fsnav-episodes/1","episode_id":")" + building + ":" + std::to_string(i) + R"(","building":")" +
         building + R"(","goal_category":"bed","floor":0,"start_m":[1.5,-2.0],"start_yaw_rad":0.25})";
}

struct EpisodeFiles {
  TempDir dir;
  std::string episodes = dir.file("episodes.jsonl");
  std::string buildings = dir.file("buildings");
  EpisodeFiles() {
    write_text(buildings + "/Alpha.json", "{}");
    write_text(buildings + "/Beta/Beta.json", "{}");
  }
  void write(const std::string& text) { write_text(episodes, text); }
};

void expect_rejected(EpisodeFiles& files, const std::string& line, const std::string& needle) {
  files.write(episode_line(0) + "\n" + line + "\n");
  try {
    load_episodes(files.episodes, files.buildings);
    ADD_FAILURE() << "accepted " << line;
  } catch (const EpisodeFileError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(files.episodes + ":2"), std::string::npos) << message;
    EXPECT_NE(message.find(needle), std::string::npos) << message;
  }
}

TEST(EvalEpisodes, LoadsAndResolvesBuildingsBothWays) {
  EpisodeFiles files;
  files.write(episode_line(0) + "\n\n" + episode_line(1, "Beta") + "\n");
  const auto episodes = load_episodes(files.episodes, files.buildings);
  ASSERT_EQ(episodes.size(), 2u);
  EXPECT_EQ(episodes[0].episode_id, "Alpha:0");
  EXPECT_EQ(episodes[0].building_path, files.buildings + "/Alpha.json");
  EXPECT_EQ(episodes[1].building_path, files.buildings + "/Beta/Beta.json");
  EXPECT_DOUBLE_EQ(episodes[0].x, 1.5);
  EXPECT_DOUBLE_EQ(episodes[0].y, -2.0);
  EXPECT_DOUBLE_EQ(episodes[0].yaw, 0.25);
}

// The fields of a line are checked by the one fsnav-episodes/1 parser
// (tests/formats/test_episodes.cpp); here its errors come through as EpisodeFileError, and
// the run's own rules name the line too.
TEST(EvalEpisodes, MalformedEpisodesNameLineAndField) {
  EpisodeFiles files;
  expect_rejected(files, "{not json", "not valid JSON");
  expect_rejected(files, episode_line(1, "Gamma"), "field 'building' names \"Gamma\"");
  expect_rejected(files, episode_line(0), "field 'episode_id' repeats");
  std::string line = episode_line(1);
  expect_rejected(files, line.replace(line.find("[1.5,-2.0]"), 10, "[1.5]"), "field 'start_m' must be [x, y]");
  files.write("\n");
  EXPECT_THROW(load_episodes(files.episodes, files.buildings), EpisodeFileError);
  EXPECT_THROW(load_episodes(files.dir.file("none.jsonl"), files.buildings), EpisodeFileError);
}

std::string with_rule(int i, const std::string& rule_json) {
  std::string line = episode_line(i);
  return line.insert(line.size() - 1, R"(,"success_rule":)" + rule_json);
}

TEST(EvalEpisodes, SuccessRuleIsReadAndALineWithoutItIsTheViewPointRule) {
  EpisodeFiles files;
  files.write(with_rule(0, R"("semexp_footprint")") + "\n" + with_rule(1, R"("semexp_footprint")") + "\n");
  const auto footprint = load_episodes(files.episodes, files.buildings);
  EXPECT_EQ(footprint.at(1).success_rule, "semexp_footprint");
  files.write(episode_line(0) + "\n" + with_rule(1, R"("habitat_view_point")") + "\n");
  const auto view_point = load_episodes(files.episodes, files.buildings);
  EXPECT_EQ(view_point.at(0).success_rule, "habitat_view_point");
  EXPECT_EQ(view_point.at(1).success_rule, "habitat_view_point");
}

TEST(EvalEpisodes, CrossFloorIsRead) {
  EpisodeFiles files;
  auto with_cross = [](int i, const std::string& value) {
    std::string line = episode_line(i);
    return line.substr(0, line.size() - 1) + R"(,"cross_floor":)" + value + "}";
  };
  files.write(with_cross(0, "true") + "\n" + with_cross(1, "false") + "\n" + episode_line(2) + "\n");
  const auto episodes = load_episodes(files.episodes, files.buildings);
  EXPECT_EQ(episodes.at(0).cross_floor, std::optional<bool>(true));
  EXPECT_EQ(episodes.at(1).cross_floor, std::optional<bool>(false));
  EXPECT_FALSE(episodes.at(2).cross_floor.has_value());
}

TEST(EvalEpisodes, MixedSuccessRulesAreRefusedNamingLineAndField) {
  EpisodeFiles files;
  // Line 1 has no rule (habitat_view_point), line 2 declares SemExp's.
  expect_rejected(files, with_rule(1, R"("semexp_footprint")"), "field 'success_rule' is \"semexp_footprint\" but");
}

std::vector<EpisodeEntry> numbered(int n) {
  std::vector<EpisodeEntry> episodes(n);
  for (int i = 0; i < n; ++i) episodes[i].episode_id = "E" + std::to_string(i);
  return episodes;
}

TEST(EvalEpisodes, SeededSubsetIsReproducibleAndInFileOrder) {
  const auto all = numbered(100);
  const auto a = seeded_subset(all, 10, 42);
  const auto b = seeded_subset(all, 10, 42);
  const auto c = seeded_subset(all, 10, 43);
  ASSERT_EQ(a.size(), 10u);
  std::vector<std::string> ids_a, ids_b, ids_c;
  for (const auto& e : a) ids_a.push_back(e.episode_id);
  for (const auto& e : b) ids_b.push_back(e.episode_id);
  for (const auto& e : c) ids_c.push_back(e.episode_id);
  EXPECT_EQ(ids_a, ids_b);
  EXPECT_NE(ids_a, ids_c);
  for (size_t i = 1; i < a.size(); ++i)
    EXPECT_LT(std::stoi(a[i - 1].episode_id.substr(1)), std::stoi(a[i].episode_id.substr(1)));
  EXPECT_EQ(std::set<std::string>(ids_a.begin(), ids_a.end()).size(), 10u);
  EXPECT_EQ(seeded_subset(all, 0, 1).size(), 100u);
  EXPECT_EQ(seeded_subset(all, 500, 1).size(), 100u);
}

TEST(EvalEpisodes, ShardsAreDisjointAndCoverTheSelection) {
  const auto all = numbered(23);
  std::multiset<std::string> seen;
  for (int i = 0; i < 4; ++i)
    for (const auto& e : shard_of(all, Shard{i, 4})) seen.insert(e.episode_id);
  EXPECT_EQ(seen.size(), 23u);
  EXPECT_EQ(std::set<std::string>(seen.begin(), seen.end()).size(), 23u);
  EXPECT_EQ(shard_of(all, Shard{0, 1}).size(), 23u);
}

TEST(EvalEpisodes, ShardTextIsChecked) {
  const Shard s = parse_shard("2/5");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 5);
  for (const char* bad : {"5/5", "-1/3", "1", "a/b", "1/0", "1/2x", ""}) EXPECT_THROW(parse_shard(bad), std::invalid_argument) << bad;
}

TEST(EvalEpisodes, EpisodeSeedsDependOnRunSeedAndEpisode) {
  EXPECT_EQ(episode_seed(1, "A:0"), episode_seed(1, "A:0"));
  EXPECT_NE(episode_seed(1, "A:0"), episode_seed(1, "A:1"));
  EXPECT_NE(episode_seed(1, "A:0"), episode_seed(2, "A:0"));
}

}  // namespace
}  // namespace fsnav::eval
