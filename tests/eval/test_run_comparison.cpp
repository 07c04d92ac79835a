// fsnav-eval compare: two runs paired by episode, pooled over draws.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "eval_fixtures.hpp"
#include "fsnav/eval/results_file.hpp"
#include "fsnav/eval/run_comparison.hpp"
#include "temp_dir.hpp"

namespace fsnav::eval {
namespace {

using testing::errored;
using testing::finished;

constexpr FailureClass kWin = FailureClass::None;
constexpr FailureClass kOut = FailureClass::StepOut;

std::vector<EpisodeRecord> run_of(const std::string& arm, const std::vector<FailureClass>& outcomes) {
  std::vector<EpisodeRecord> records;
  for (size_t i = 0; i < outcomes.size(); ++i) records.push_back(finished("e" + std::to_string(i), arm, outcomes[i], 0.5));
  return records;
}

TEST(RunComparison, OneDrawIsThePairedComparison) {
  const auto before = run_of("full", {kWin, kOut, kOut, kWin, kOut, kOut, kWin, kOut});
  const auto after = run_of("full", {kWin, kWin, kWin, kOut, kWin, kOut, kWin, kWin});
  const RunComparison c = compare_runs({{before, after}}, "full", "full", {2000, 4});
  EXPECT_EQ(c.episodes, 8);
  EXPECT_EQ(c.draws, 1);
  EXPECT_DOUBLE_EQ(c.sr_before, 37.5);
  EXPECT_DOUBLE_EQ(c.sr_after, 75.0);
  EXPECT_DOUBLE_EQ(c.delta_sr, 37.5);
  EXPECT_DOUBLE_EQ(c.spl_after, 37.5);  // six successes of SPL 0.5 in eight
  EXPECT_EQ(c.gained, 4);
  EXPECT_EQ(c.lost, 1);
  // The stats' interval is before minus after; this one is after minus before.
  std::vector<bool> b, a;
  for (const auto& r : before) b.push_back(r.success);
  for (const auto& r : after) a.push_back(r.success);
  const Interval paired = paired_bootstrap_ci(b, a, {2000, 4});
  EXPECT_NEAR(c.ci95.lo, -paired.hi, 1e-9);
  EXPECT_NEAR(c.ci95.hi, -paired.lo, 1e-9);
  EXPECT_DOUBLE_EQ(c.mcnemar.p, mcnemar(1, 4).p);
}

TEST(RunComparison, DrawsPoolEpisodeByEpisode) {
  // Draw 1: after gains e0; draw 2: after loses e1. Pooled: 0 points, 1 gained, 1 lost.
  const RunComparison c = compare_runs({{run_of("full", {kOut, kWin, kWin}), run_of("full", {kWin, kWin, kWin})},
                                        {run_of("full", {kOut, kWin, kOut}), run_of("full", {kOut, kOut, kOut})}},
                                       "full", "full", {2000, 1});
  EXPECT_EQ(c.episodes, 3);
  EXPECT_EQ(c.draws, 2);
  EXPECT_DOUBLE_EQ(c.sr_before, 50.0);
  EXPECT_DOUBLE_EQ(c.sr_after, 50.0);
  EXPECT_EQ(c.gained, 1);
  EXPECT_EQ(c.lost, 1);
  EXPECT_LE(c.ci95.lo, 0.0);
  EXPECT_GE(c.ci95.hi, 0.0);
}

TEST(RunComparison, IdenticalRunsDifferByNothing) {
  const auto run = run_of("full", {kWin, kOut, kWin, kOut, kOut});
  const RunComparison c = compare_runs({{run, run}, {run, run}}, "full", "full", {});
  EXPECT_DOUBLE_EQ(c.delta_sr, 0.0);
  EXPECT_DOUBLE_EQ(c.ci95.lo, 0.0);
  EXPECT_DOUBLE_EQ(c.ci95.hi, 0.0);
  EXPECT_DOUBLE_EQ(c.mcnemar.p, 1.0);
}

TEST(RunComparison, ComparesTwoArmsOfOneRun) {
  auto run = run_of("reactive_only", {kOut, kOut, kWin});
  for (auto& r : run_of("full", {kWin, kOut, kWin})) run.push_back(r);
  const RunComparison c = compare_runs({{run, run}}, "reactive_only", "full", {});
  EXPECT_EQ(c.episodes, 3);
  EXPECT_NEAR(c.delta_sr, 100.0 / 3, 1e-9);
  EXPECT_EQ(c.gained, 1);
}

TEST(RunComparison, PairsOnlyEpisodesFinishedUnderBothInEveryDraw) {
  auto before = run_of("full", {kWin, kWin, kWin});
  before.push_back(errored("e3", "full"));
  auto after = run_of("full", {kOut, kWin, kWin, kWin});  // e3 finished only after
  auto second_before = run_of("full", {kWin, kWin});      // e2 missing from draw 2
  auto second_after = run_of("full", {kWin, kWin, kWin, kWin});
  const RunComparison c = compare_runs({{before, after}, {second_before, second_after}}, "full", "full", {});
  EXPECT_EQ(c.episodes, 2);  // e0, e1
  EXPECT_EQ(c.lost, 1);      // e0 in draw 1
}

TEST(RunComparison, SaysWhichDrawHasNothingToCompare) {
  EXPECT_THROW(compare_runs({}, "full", "full", {}), std::invalid_argument);
  const auto run = run_of("full", {kWin});
  try {
    compare_runs({{run, run}, {run, run_of("reactive_only", {kWin})}}, "full", "full", {});
    FAIL() << "a draw without the arm compared";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("draw 2"), std::string::npos) << e.what();
  }
}

TEST(RunComparison, LoadsARunFolderWithItsShards) {
  const fsnav::testing::TempDir dir;
  std::filesystem::create_directories(dir.path() / "shard0");
  std::filesystem::create_directories(dir.path() / "shard1");
  const auto all = run_of("full", {kWin, kOut, kWin});
  write_results((dir.path() / "shard0" / "episodes.jsonl").string(), {all[0], all[1]});
  write_results((dir.path() / "shard1" / "episodes.jsonl").string(), {all[2]});
  EXPECT_EQ(load_run(dir.str()).size(), 3u);
  EXPECT_EQ(load_run((dir.path() / "shard1" / "episodes.jsonl").string()).size(), 1u);
}

TEST(RunComparison, NamesAMissingOrEmptyRun) {
  const fsnav::testing::TempDir dir;
  for (const std::string& path : {dir.file("nothing-here"), dir.str()}) {
    try {
      load_run(path);
      FAIL() << path;
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
  }
  // The same record in two shards is the shards' error, named by merge_results.
  std::filesystem::create_directories(dir.path() / "a");
  std::filesystem::create_directories(dir.path() / "b");
  const auto one = run_of("full", {kWin});
  write_results((dir.path() / "a" / "episodes.jsonl").string(), one);
  write_results((dir.path() / "b" / "episodes.jsonl").string(), one);
  EXPECT_THROW(load_run(dir.str()), std::runtime_error);
}

TEST(RunComparison, PrintsAndSerialisesTheFigures) {
  const RunComparison c = compare_runs({{run_of("full", {kOut, kWin}), run_of("full", {kWin, kWin})}}, "full", "full", {});
  const std::string text = format_comparison(c);
  EXPECT_NE(text.find("2 episodes x 1 draw, full -> full"), std::string::npos) << text;
  EXPECT_NE(text.find("SR   50.0 -> 100.0 %"), std::string::npos) << text;
  const nlohmann::json j = to_json(c);
  EXPECT_EQ(j.at("gained"), 1);
  EXPECT_DOUBLE_EQ(j.at("delta_sr").get<double>(), 50.0);
}

}  // namespace
}  // namespace fsnav::eval
