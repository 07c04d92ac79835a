// Reproducibility of `fsnav-eval run` on the real stack (issue 8: "shard + merge gives the same
// results as one unsharded run"), DDS domains 220-225. The real fsnav-eval starts the six real
// services itself (fast mode, the sim VLM) on three episodes of a building made by the sim's
// generator, under `full` and `reactive_only`: once unsharded, then as shards 0/2 and 1/2 side
// by side (each with its own stack), merged by `fsnav-eval merge`. Every record must be the same
// in both, field for field except the wall time. The two are different runs (another run id,
// another stack, another DDS domain, another order of episodes per stack), so this also covers
// "the same command twice gives the same results".
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fsnav/building/building.hpp"
#include "fsnav/building/categories.hpp"
#include "fsnav/common/process.hpp"
#include "fsnav/episodes/episodes.hpp"
#include "fsnav/sim_bridge/episode_sampler.hpp"
#include "fsnav/sim_bridge/generator.hpp"
#include "sim/sim_fixtures.hpp"
#include "support/shipped_config.hpp"

namespace fsnav::integration {
namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using nlohmann::json;

constexpr uint64_t kBuildingSeed = 4, kEpisodeSeed = 3;
constexpr size_t kEpisodes = 3;
constexpr double kMinGeodesicM = 3.0, kMaxGeodesicM = 8.0;  // short episodes keep the test quick
constexpr int kMaxSteps = 200;                               // a failed episode ends at this cap
constexpr auto kRunTimeout = 180s;                           // one fsnav-eval invocation, stack start included

using fsnav::testing::edit_config;
using fsnav::testing::read_text;

// The shipped configs with the camera at 320×240, the sim cache outside the copy, DDS domains
// of this test only, a lower step cap and no charts or maps in the report.
void write_configs(const fs::path& config, const fs::path& work) {
  ASSERT_NO_FATAL_FAILURE(fsnav::testing::copy_shipped_config(config));
  edit_config(config / "sim_bridge.yaml", "width: *640", "width: 320");
  edit_config(config / "sim_bridge.yaml", "height: *480", "height: 240");
  edit_config(config / "sim_bridge.yaml", "cache_dir: *[^ #\n]+", "cache_dir: " + (work / "cache").string());
  edit_config(config / "eval.yaml", "max_steps: *[0-9]+", "max_steps: " + std::to_string(kMaxSteps));
  edit_config(config / "eval.yaml", "first: *[0-9]+", "first: 220");
  edit_config(config / "eval.yaml", "last: *[0-9]+", "last: 225");
  edit_config(config / "eval.yaml", "gnuplot: *[^ #\n]+", "gnuplot: \"\"");
  edit_config(config / "eval.yaml", "map_command: *\\[[^\n]*\\]", "map_command: []");
  edit_config(config / "eval.yaml", "map3d_command: *\\[[^\n]*\\]", "map3d_command: []");
}

// The first kEpisodes short episodes the sim's sampler draws in a small generated building,
// as an fsnav-episodes/1 file; the building JSON goes to `buildings`.
void write_episodes(const fs::path& buildings, const fs::path& episodes_file) {
  const building::Building building = sim_bridge::testing::small_generated_building("repro", kBuildingSeed);
  fs::create_directories(buildings);
  const auto written = building::write_building(building, buildings.string());
  ASSERT_TRUE(written) << written.error();
  std::ofstream out(episodes_file);
  size_t count = 0;
  for (const auto& e : sim_bridge::sample_episodes(building, building::hm3d_categories(), 40, kEpisodeSeed)) {
    if (count == kEpisodes) break;
    if (e.geodesic_m < kMinGeodesicM || e.geodesic_m > kMaxGeodesicM) continue;
    out << episodes::to_json_line(e) << "\n";
    ++count;
  }
  ASSERT_EQ(count, kEpisodes) << "the sampler drew too few episodes of " << kMinGeodesicM << "-" << kMaxGeodesicM
                              << " m";
}

// One results file's lines as JSON, the wall time dropped, in (arm, episode) order.
std::vector<json> records_without_wall_time(const fs::path& results) {
  std::ifstream in(results);
  std::vector<json> records;
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    json record = json::parse(line);
    record.erase("wall_s");
    records.push_back(std::move(record));
  }
  const auto key = [](const json& r) { return r.value("arm", "") + "/" + r.value("episode_id", ""); };
  std::sort(records.begin(), records.end(), [&](const json& a, const json& b) { return key(a) < key(b); });
  return records;
}

class ReproducibleEval : public ::testing::Test {
 protected:
  void SetUp() override {
    fs::remove_all(work_);
    fs::create_directories(work_);
    ASSERT_NO_FATAL_FAILURE(write_configs(config_, work_));
    ASSERT_NO_FATAL_FAILURE(write_episodes(work_ / "buildings", episodes_));
  }

  // Starts `fsnav-eval <words...>` with its output in <work>/<log>.
  Process start_eval(std::vector<std::string> words, const std::string& log) const {
    return Process({std::string(FSNAV_BIN_DIR) + "/fsnav-eval", std::move(words), {}, (work_ / log).string(),
                    (work_ / log).string()});
  }

  // The run command for the results folder <work>/<out>.
  std::vector<std::string> run_words(const std::string& out, const std::string& shard) const {
    return {"run",
            "--buildings", (work_ / "buildings").string(),
            "--episodes", episodes_.string(),
            "--arms", "full,reactive_only",
            "--seed", "5",
            "--shard", shard,
            "--out", (work_ / out).string(),
            "--timeout-s", "120",
            "--config-dir", config_.string(),
            "--stack-bin-dir", FSNAV_BIN_DIR,
            "--log-level", "info"};
  }

  // Waits for a started fsnav-eval; its exit status must be 0.
  void expect_success(Process& eval, const std::string& log) const {
    const auto status = eval.wait(std::chrono::duration_cast<std::chrono::milliseconds>(kRunTimeout));
    ASSERT_TRUE(status.has_value()) << log << ": fsnav-eval did not finish\n" << read_text(work_ / log);
    ASSERT_EQ(*status, 0) << log << "\n" << read_text(work_ / log);
  }

  // Kept when the test fails: the runs' logs and results are there.
  void TearDown() override {
    if (HasFailure())
      std::printf("logs and results kept in %s\n", work_.c_str());
    else
      fs::remove_all(work_);
  }

  fs::path work_ = fs::temp_directory_path() / ("fsnav-reproducible-eval-" + std::to_string(::getpid()));
  fs::path config_ = work_ / "config";
  fs::path episodes_ = work_ / "episodes.jsonl";
};

TEST_F(ReproducibleEval, ShardedAndMergedRunEqualsTheUnshardedRun) {
  Process unsharded = start_eval(run_words("unsharded", "0/1"), "unsharded.log");
  ASSERT_NO_FATAL_FAILURE(expect_success(unsharded, "unsharded.log"));
  // Side by side: shard i looks for a free domain from 220 + i, each starts its own stack.
  Process shard0 = start_eval(run_words("shard0", "0/2"), "shard0.log");
  Process shard1 = start_eval(run_words("shard1", "1/2"), "shard1.log");
  ASSERT_NO_FATAL_FAILURE(expect_success(shard0, "shard0.log"));
  ASSERT_NO_FATAL_FAILURE(expect_success(shard1, "shard1.log"));
  Process merge = start_eval({"merge", "--out", (work_ / "merged.jsonl").string(),
                              (work_ / "shard0" / "episodes.jsonl").string(),
                              (work_ / "shard1" / "episodes.jsonl").string()},
                             "merge.log");
  ASSERT_NO_FATAL_FAILURE(expect_success(merge, "merge.log"));

  const auto whole = records_without_wall_time(work_ / "unsharded" / "episodes.jsonl");
  const auto merged = records_without_wall_time(work_ / "merged.jsonl");
  ASSERT_EQ(whole.size(), 2 * kEpisodes) << "every episode under both arms, once";
  ASSERT_EQ(merged.size(), whole.size());
  for (size_t i = 0; i < whole.size(); ++i) EXPECT_EQ(whole[i].dump(), merged[i].dump()) << "record " << i;

  // Not vacuous: every episode ran to a result, and the slow layer really asked the model.
  bool full_called_the_model = false;
  for (const json& r : whole) {
    EXPECT_FALSE(r.contains("error")) << r.dump();
    if (r.value("arm", "") == "full" && (r.value("calls", 0) > 0 || r.value("gate_calls", 0) > 0))
      full_called_the_model = true;
  }
  EXPECT_TRUE(full_called_the_model) << "no full episode made a model call";
}

}  // namespace
}  // namespace fsnav::integration
