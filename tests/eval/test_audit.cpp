// The slow-layer audit: per-loop counts from episode logs joined to the run's records.
#include <gtest/gtest.h>

#include <filesystem>

#include "fsnav/eval/audit.hpp"
#include "map/sample_log.hpp"
#include "temp_dir.hpp"

namespace fsnav::eval {
namespace {

EpisodeRecord record(const std::string& arm, const std::string& id, bool success) {
  EpisodeRecord r;
  r.arm = arm;
  r.episode_id = id;
  r.benchmark = "hm3d-like";
  r.success = success;
  return r;
}

episode_log::LoggedTrigger trigger(const std::string& kind, const std::string& resolution, const std::string& base,
                                const std::string& model, long calls = 0) {
  episode_log::LoggedTrigger t;
  t.kind = kind;
  t.resolution = resolution;
  t.base_choice = base;
  t.model_choice = model;
  t.calls = calls;
  if (resolution == "fallback") t.fallback = "declined";
  return t;
}

const LoopAudit& loop(const ArmAudit& arm, const std::string& name) {
  for (const LoopAudit& l : arm.loops)
    if (l.loop == name) return l;
  throw std::logic_error("no loop " + name);
}

}  // namespace

TEST(Audit, CountsPerLoopAndSplitsEpisodesByWhetherTheModelDiffered) {
  const std::vector<EpisodeRecord> records{record("full", "e1", true), record("full", "e2", false),
                                           record("full", "e3", true), record("full", "e4", true)};
  auto differ = trigger("distant_frontier", "command", "frontier 3", "frontier 7", 2);
  differ.base_value = 0.6, differ.model_value = 0.4;
  std::vector<EpisodeTriggers> logs{
      {"full", "e1", {differ, trigger("contact_stall", "fallback", "heading +30", "", 1)}},
      {"full", "e2", {trigger("distant_frontier", "command", "frontier 1", "frontier 1", 1),
                      trigger("frontier_exhaustion", "command", "no target", "target (1.00, 2.00)", 1)}},
      {"full", "e3", {}}};  // e4 has no log
  const auto arms = audit_slow_layer(records, logs);
  ASSERT_EQ(arms.size(), 1u);
  const ArmAudit& full = arms[0];
  EXPECT_EQ(full.episodes, 3);
  EXPECT_EQ(full.successes, 2);
  EXPECT_EQ(full.records_without_log, 1);

  const LoopAudit& frontier = loop(full, "distant_frontier");
  EXPECT_EQ(frontier.episodes_triggered, 2);
  EXPECT_EQ(frontier.triggers, 2);
  EXPECT_EQ(frontier.calls, 3);
  EXPECT_EQ(frontier.commands, 2);
  EXPECT_EQ(frontier.differs, 1);
  EXPECT_NEAR(frontier.value_gap / frontier.valued_differs, 0.2, 1e-12);
  EXPECT_EQ(frontier.episodes_differ, 1);
  EXPECT_EQ(frontier.successes_differ, 1);
  EXPECT_EQ(frontier.episodes_same, 1);
  EXPECT_EQ(frontier.successes_same, 0);

  const LoopAudit& recovery = loop(full, "recovery");
  EXPECT_EQ(recovery.triggers, 1);
  EXPECT_EQ(recovery.fallbacks.at("declined"), 1);
  EXPECT_EQ(recovery.differs, 0);
  EXPECT_EQ(loop(full, "rescan").episodes_differ, 1);
  EXPECT_EQ(loop(full, "floor_change").episodes_triggered, 0);

  const std::string table = format_audit(arms);
  EXPECT_NE(table.find("| distant_frontier | 66.7 % (2/3) | 0.67 | 1.00 |"), std::string::npos) << table;
  EXPECT_NE(table.find("1 records without a log"), std::string::npos) << table;
}

TEST(Audit, ReadsTheEpisodeLogsTheBaseWritesAndNamesAnUnreadableOne) {
  testing::TempDir dir;
  episode_log::EpisodeLog log = map::testing::sample_log();
  log.episode_id = "full/hm3d-like:7";
  log.arm = "full";
  log.triggers.clear();
  auto t = trigger("distant_frontier", "command", "frontier 2", "frontier 5", 2);
  t.base_value = 0.5;
  t.image_calls = 1;
  log.triggers.push_back(t);
  ASSERT_TRUE(episode_log::write_episode_log(log, dir.path().string()));
  std::filesystem::create_directories(dir.path() / "broken");

  std::vector<std::string> problems;
  const auto read = read_episode_triggers(dir.path().string(), problems);
  ASSERT_EQ(read.size(), 1u);
  EXPECT_EQ(read[0].arm, "full");
  EXPECT_EQ(read[0].episode_id, "hm3d-like:7");
  ASSERT_EQ(read[0].triggers.size(), 1u);
  EXPECT_EQ(read[0].triggers[0].model_choice, "frontier 5");
  EXPECT_EQ(read[0].triggers[0].base_value, 0.5);
  EXPECT_FALSE(read[0].triggers[0].model_value);
  EXPECT_EQ(read[0].triggers[0].image_calls, 1u);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("broken"), std::string::npos) << problems[0];
}

}  // namespace fsnav::eval
