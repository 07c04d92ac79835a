// fsnav-eval end to end against a fake stack over DDS (own domains 141-149): results and
// report, shard + merge == unsharded, a real kill and resume, timeouts, malformed input.
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <thread>

#include "fsnav/common/process.hpp"
#include "fsnav/eval/results_file.hpp"
#include "temp_dir.hpp"

namespace fsnav::eval {
namespace {

using testing::read_text;
using testing::TempDir;
using testing::write_text;

const std::string kBin = FSNAV_BIN_DIR;
const std::string kConfig = std::string(FSNAV_SOURCE_DIR) + "/config";
// Both ends get the loopback configuration explicitly, as the launcher does for a stack.
const std::string kDdsUri = "file://" + kConfig + "/cyclonedds.xml";

struct Workspace {
  TempDir dir;
  std::string episodes = dir.file("episodes.jsonl");
  std::string buildings = dir.file("buildings");
  // rule: the success_rule every line declares; empty: lines without one.
  explicit Workspace(int count, const std::string& rule = "") {
    std::string text;
    const std::string declared = rule.empty() ? "" : R"(,"success_rule":")" + rule + "\"";
    for (int i = 0; i < count; ++i) {
      const std::string building = i % 2 ? "Beta" : "Alpha";
      text += R"({"episode_id":")" + building + ":" + std::to_string(i) + R"(","building":")" + building +
              R"(","goal_category":"tv_monitor","floor":0,"start_m":[0.5,1.5],"start_yaw_rad":1.0)" + declared + "}\n";
    }
    write_text(episodes, text);
    write_text(buildings + "/Alpha.json", "{}");
    write_text(buildings + "/Beta.json", "{}");
  }
};

std::unique_ptr<Process> fake_stack(int domain, std::vector<std::string> extra = {}) {
  ProcessSpec spec;
  spec.program = kBin + "/fsnav_test_eval_fake_stack";
  spec.args = {"--domain", std::to_string(domain)};
  spec.args.insert(spec.args.end(), extra.begin(), extra.end());
  spec.env["CYCLONEDDS_URI"] = kDdsUri;
  return std::make_unique<Process>(spec);
}

ProcessSpec eval_spec(const std::vector<std::string>& args, const std::string& output) {
  ProcessSpec spec;
  spec.program = kBin + "/fsnav-eval";
  spec.args = args;
  if (args.front() != "merge") spec.args.insert(spec.args.end(), {"--config-dir", kConfig});
  spec.env["CYCLONEDDS_URI"] = kDdsUri;
  spec.stdout_file = output;
  spec.stderr_file = output + ".err";
  return spec;
}

int run_eval(const std::vector<std::string>& args, const std::string& output) {
  Process eval(eval_spec(args, output));
  const auto status = eval.wait(std::chrono::seconds(120));
  return status.value_or(-1);
}

std::vector<std::string> run_args(const Workspace& w, const std::string& out, int domain, const std::string& arms,
                                  std::vector<std::string> extra = {}) {
  std::vector<std::string> args{"run",   "--buildings", w.buildings, "--episodes", w.episodes, "--arms", arms,
                                "--out", out,           "--attach",  std::to_string(domain), "--seed", "5"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

std::vector<std::string> canonical(const std::string& results) {
  std::vector<std::string> lines;
  for (auto r : load_results(results).records) {
    r.wall_s = 0;
    lines.push_back(to_json_line(r));
  }
  std::sort(lines.begin(), lines.end());
  return lines;
}

TEST(EvalCli, RunWritesResultsTablesAndReport) {
  Workspace w(6);
  auto stack = fake_stack(141);
  const std::string out = w.dir.file("out");
  ASSERT_EQ(run_eval(run_args(w, out, 141, "full,greedy_frontier,reactive_only"), w.dir.file("run.txt")), 0)
      << read_text(w.dir.file("run.txt.err"));
  const auto records = load_results(out + "/episodes.jsonl").records;
  ASSERT_EQ(records.size(), 18u);
  EXPECT_EQ(records[0].benchmark, "episodes");
  EXPECT_EQ(records[2].arm, "reactive_only");
  EXPECT_EQ(records[2].counters.calls, 0);  // the fake stack saw slow_layer false
  EXPECT_NE(read_text(w.dir.file("run.txt")).find("Table 2"), std::string::npos);
  EXPECT_TRUE(std::filesystem::exists(out + "/report.md"));
  EXPECT_TRUE(std::filesystem::exists(out + "/report.html"));

  ASSERT_EQ(run_eval({"stats", "--results", out + "/episodes.jsonl", "--json"}, w.dir.file("stats.json")), 0);
  const auto stats = nlohmann::json::parse(read_text(w.dir.file("stats.json")));
  const auto& greedy = stats.at("arms").at("greedy_frontier");
  for (const char* key : {"sr", "spl", "calls", "img", "think_s", "delta_sr", "ci95_lo", "ci95_hi", "mcnemar_chi2",
                          "mcnemar_p", "failure_classes"})
    EXPECT_TRUE(greedy.contains(key)) << key;
  double sum = 0;
  for (const auto& [name, value] : greedy.at("failure_classes").items()) sum += value.get<double>();
  EXPECT_NEAR(sum, greedy.at("delta_sr").get<double>(), 1e-9);

  ASSERT_EQ(run_eval({"report", "--results", out + "/episodes.jsonl", "--out", w.dir.file("again")},
                     w.dir.file("report.txt")),
            0);
  EXPECT_TRUE(std::filesystem::exists(w.dir.file("again/report.md")));
}

// The set's rule reaches the sim (the fake stack echoes it), run.json, the records, the
// report and stats --json; every record carries the end state.
TEST(EvalCli, SuccessRuleTravelsFromTheSetToRunJsonRecordsAndReport) {
  Workspace w(6, "semexp_footprint");
  auto stack = fake_stack(149);
  const std::string out = w.dir.file("out");
  ASSERT_EQ(run_eval(run_args(w, out, 149, "full,reactive_only"), w.dir.file("run.txt")), 0)
      << read_text(w.dir.file("run.txt.err"));
  EXPECT_EQ(nlohmann::json::parse(read_text(out + "/run.json")).at("success_rule"), "semexp_footprint");
  const auto records = load_results(out + "/episodes.jsonl").records;
  ASSERT_EQ(records.size(), 12u);
  for (const auto& r : records) {
    ASSERT_TRUE(r.ok()) << r.error;  // an error line: the sim echoed another rule
    EXPECT_EQ(r.success_rule, "semexp_footprint");
    ASSERT_TRUE(r.end) << r.key();
    EXPECT_EQ(r.end->pose[0], 0.5);  // the fake stack ends where the episode starts
  }
  EXPECT_NE(read_text(out + "/report.md").find("Success rule: semexp_footprint."), std::string::npos);
  EXPECT_NE(read_text(out + "/report.md").find("DTS"), std::string::npos);
  ASSERT_EQ(run_eval({"stats", "--results", out + "/episodes.jsonl", "--json"}, w.dir.file("stats.json")), 0);
  const auto stats = nlohmann::json::parse(read_text(w.dir.file("stats.json")));
  EXPECT_EQ(stats.at("success_rules"), nlohmann::json::array({"semexp_footprint"}));
  EXPECT_TRUE(stats.at("arms").at("reactive_only").at("failure_classes").contains("near_miss"));
  EXPECT_TRUE(stats.at("arms").at("full").at("dts_m").is_number());
}

TEST(EvalCli, ShardsMergeToTheUnshardedRun) {
  Workspace w(9);
  auto whole_stack = fake_stack(142);
  auto stack_a = fake_stack(143);
  auto stack_b = fake_stack(144);
  const std::string arms = "full,one_shot";
  ASSERT_EQ(run_eval(run_args(w, w.dir.file("whole"), 142, arms), w.dir.file("whole.txt")), 0);
  // Both shards at once, each on its own domain.
  Process shard_a(eval_spec(run_args(w, w.dir.file("a"), 143, arms, {"--shard", "0/2"}), w.dir.file("a.txt")));
  Process shard_b(eval_spec(run_args(w, w.dir.file("b"), 144, arms, {"--shard", "1/2"}), w.dir.file("b.txt")));
  ASSERT_EQ(shard_a.wait(std::chrono::seconds(120)).value_or(-1), 0) << read_text(w.dir.file("a.txt.err"));
  ASSERT_EQ(shard_b.wait(std::chrono::seconds(120)).value_or(-1), 0) << read_text(w.dir.file("b.txt.err"));
  EXPECT_EQ(load_results(w.dir.file("a/episodes.jsonl")).records.size(), 10u);
  ASSERT_EQ(run_eval({"merge", "--out", w.dir.file("merged.jsonl"), w.dir.file("a/episodes.jsonl"),
                      w.dir.file("b/episodes.jsonl")},
                     w.dir.file("merge.txt")),
            0);
  EXPECT_EQ(canonical(w.dir.file("merged.jsonl")), canonical(w.dir.file("whole/episodes.jsonl")));
  // Merging a shard with itself records it twice: refused.
  EXPECT_EQ(run_eval({"merge", "--out", w.dir.file("twice.jsonl"), w.dir.file("a/episodes.jsonl"),
                      w.dir.file("a/episodes.jsonl")},
                     w.dir.file("twice.txt")),
            1);
  // compare: the whole run's folder against the merged shards: the same outcomes, nothing gained
  // or lost; a draw on one side only is a usage error.
  ASSERT_EQ(run_eval({"compare", "--before", w.dir.file("whole"), "--after", w.dir.file("merged.jsonl"), "--arm",
                      "one_shot", "--json"},
                     w.dir.file("compare.json")),
            0)
      << read_text(w.dir.file("compare.json.err"));
  const auto compared = nlohmann::json::parse(read_text(w.dir.file("compare.json")));
  EXPECT_EQ(compared.at("episodes"), 9);
  EXPECT_EQ(compared.at("gained"), 0);
  EXPECT_EQ(compared.at("lost"), 0);
  EXPECT_EQ(run_eval({"compare", "--before", w.dir.file("whole") + "," + w.dir.file("a"), "--after",
                      w.dir.file("merged.jsonl")},
                     w.dir.file("uneven.txt")),
            2);
  EXPECT_NE(read_text(w.dir.file("uneven.txt.err")).find("one of each per draw"), std::string::npos);
}

TEST(EvalCli, KilledRunResumesAndRecordsNothingTwice) {
  Workspace w(10);
  // 20 records 150 ms apart: a starved test thread still catches the run between 5 and 20.
  auto slow_stack = fake_stack(145, {"--delay-ms", "150"});
  auto reference_stack = fake_stack(146);
  const std::string arms = "full,no_rescan";
  const std::string results = w.dir.file("out/episodes.jsonl");
  {
    Process eval(eval_spec(run_args(w, w.dir.file("out"), 145, arms), w.dir.file("first.txt")));
    for (int i = 0; i < 2000 && load_results(results, TornTail::Tolerate).records.size() < 5; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    eval.signal(SIGKILL);
    eval.wait(std::chrono::seconds(10));
  }
  const size_t before = load_results(results, TornTail::Tolerate).records.size();
  ASSERT_GE(before, 5u);
  ASSERT_LT(before, 20u);
  // As if the kill had landed mid-write.
  std::ofstream(results, std::ios::app) << R"({"episode_id":"Alpha:)";
  ASSERT_EQ(run_eval(run_args(w, w.dir.file("out"), 145, arms), w.dir.file("second.txt")), 0)
      << read_text(w.dir.file("second.txt.err"));
  EXPECT_NE(read_text(w.dir.file("second.txt.err")).find("torn"), std::string::npos);
  ASSERT_EQ(run_eval(run_args(w, w.dir.file("reference"), 146, arms), w.dir.file("reference.txt")), 0);
  EXPECT_EQ(canonical(results), canonical(w.dir.file("reference/episodes.jsonl")));
}

TEST(EvalCli, UnansweredEpisodeBecomesAnErrorLine) {
  Workspace w(3);
  auto stack = fake_stack(147, {"--ignore", "Beta:1"});
  const std::string out = w.dir.file("out");
  // The limit applies to the answered episodes too: 5 s so a starved fake stack still makes it.
  ASSERT_EQ(run_eval(run_args(w, out, 147, "full", {"--timeout-s", "5"}), w.dir.file("run.txt")), 0)
      << read_text(w.dir.file("run.txt.err"));
  const auto records = load_results(out + "/episodes.jsonl").records;
  ASSERT_EQ(records.size(), 3u);
  EXPECT_TRUE(records[0].ok());
  EXPECT_FALSE(records[1].ok());
  EXPECT_NE(records[1].error.find("timeout"), std::string::npos);
  EXPECT_TRUE(records[2].ok());
}

TEST(EvalCli, ResumeWithOtherOptionsAndMalformedInputAreRefused) {
  Workspace w(2);
  auto stack = fake_stack(148);
  const std::string out = w.dir.file("out");
  ASSERT_EQ(run_eval(run_args(w, out, 148, "full"), w.dir.file("run.txt")), 0);
  auto other_seed = run_args(w, out, 148, "full");
  other_seed[std::find(other_seed.begin(), other_seed.end(), "--seed") - other_seed.begin() + 1] = "6";
  EXPECT_EQ(run_eval(other_seed, w.dir.file("seed.txt")), 1);
  EXPECT_NE(read_text(w.dir.file("seed.txt.err")).find("seed"), std::string::npos);

  const std::string bad = w.dir.file("bad.jsonl");
  write_text(bad, read_text(out + "/episodes.jsonl") + "{\"episode_id\": 3}\n");
  EXPECT_EQ(run_eval({"stats", "--results", bad}, w.dir.file("bad.txt")), 1);
  EXPECT_NE(read_text(w.dir.file("bad.txt.err")).find("bad.jsonl:3"), std::string::npos)
      << read_text(w.dir.file("bad.txt.err"));
  EXPECT_EQ(run_eval({"run", "--arms", "full", "--out", out}, w.dir.file("usage.txt")), 2);
  EXPECT_EQ(run_eval({"run", "--limit", "many"}, w.dir.file("limit.txt")), 2);
  EXPECT_EQ(run_eval({"run", "--timeout-s", "soon"}, w.dir.file("timeout.txt")), 2);
  EXPECT_NE(read_text(w.dir.file("timeout.txt.err")).find("--timeout-s"), std::string::npos);
  EXPECT_EQ(run_eval({"stats", "--results", w.dir.file("missing.jsonl")}, w.dir.file("missing.txt")), 1);
  EXPECT_NE(read_text(w.dir.file("missing.txt.err")).find("no such results file"), std::string::npos);
}

}  // namespace
}  // namespace fsnav::eval
