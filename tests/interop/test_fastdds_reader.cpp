// fsnav's DDS contract read by another vendor (issue 22; label interop, DDS domain 228): the
// real stack under fsnav-launch, a real `fsnav-eval run --attach` on two short episodes under
// two arms, and beside them a reader built with eProsima Fast DDS 2.9 from fastddsgen's code of
// idl/fsnav.idl (fastdds_reader.cpp), joined on loopback before the first episode. What it
// decoded must be what the stack published: the clock rises, every step trace carries an
// `<arm>/<episode>` id of the run, and every episode result equals the record fsnav-eval wrote.
// `fsnav-spy list` meanwhile names the foreign participant by vendor, GUID prefix and name.
// Skipped, saying why, when CMake did not find fastddsgen and libfastrtps-dev.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <vector>

#include "fsnav/building/building.hpp"
#include "fsnav/building/categories.hpp"
#include "fsnav/common/process.hpp"
#include "fsnav/common/wait.hpp"
#include "fsnav/eval/results_file.hpp"
#include "fsnav/episodes/episodes.hpp"
#include "fsnav/sim_bridge/episode_sampler.hpp"
#include "sim/sim_fixtures.hpp"
#include "support/shipped_config.hpp"

namespace {

using namespace std::chrono_literals;
namespace fs = std::filesystem;
using fsnav::testing::edit_config;
using fsnav::testing::read_text;
using nlohmann::json;

constexpr int kDomain = 228;  // no other test uses it
constexpr size_t kEpisodes = 2;
constexpr const char* kArms = "full,reactive_only";
constexpr size_t kArmCount = 2;
constexpr const char* kReaderName = "fsnav_interop_reader";
const std::string kBin = FSNAV_BIN_DIR;
const std::string kReader = FSNAV_FASTDDS_READER;

// The topics the reader must have matched before the first episode: later samples are not lost.
const std::vector<std::string> kReaderTopics{"fsnav/sim/clock", "fsnav/trace/step", "fsnav/episode/result"};
constexpr const char* kWarmUpEpisode = "warm-up:0";  // the first episode again, under its own id

std::vector<json> json_lines(const fs::path& file) {
  std::vector<json> lines;
  std::ifstream in(file);
  for (std::string line; std::getline(in, line);) {
    const json parsed = json::parse(line, nullptr, false);
    if (!parsed.is_discarded()) lines.push_back(parsed);  // a line still being written is not yet JSON
  }
  return lines;
}

// The pids of the services fsnav-launch logged as started ("started sim_bridge (pid 4242)").
std::vector<pid_t> started_pids(const std::string& launch_log) {
  std::vector<pid_t> pids;
  const std::regex started("started [a-z_]+ \\(pid ([0-9]+)\\)");
  for (auto it = std::sregex_iterator(launch_log.begin(), launch_log.end(), started); it != std::sregex_iterator(); ++it)
    pids.push_back(static_cast<pid_t>(std::stol((*it)[1])));
  return pids;
}

// The decoded samples of one topic (not the reader's "event" lines, which name topics too).
std::vector<json> of_topic(const std::vector<json>& lines, const std::string& topic) {
  std::vector<json> out;
  for (const auto& line : lines)
    if (!line.contains("event") && line.value("topic", "") == topic) out.push_back(line);
  return out;
}

class FastddsReader : public ::testing::Test {
 protected:
  void SetUp() override {
    if (kReader.empty())
      GTEST_SKIP() << std::string(FSNAV_INTEROP_MISSING)
                   << " not found when CMake configured: no Fast DDS reader was built (scripts/setup installs the "
                      "Debian packages fastddsgen and libfastrtps-dev; then reconfigure)";
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    ASSERT_NO_FATAL_FAILURE(write_configs());
    ASSERT_NO_FATAL_FAILURE(write_episodes());
  }

  void TearDown() override {
    // Reader and fsnav-eval first, then the launcher, which stops the six services.
    if (reader_) reader_->stop();
    if (eval_) eval_->stop();
    if (launcher_) {
      EXPECT_EQ(launcher_->stop(10000ms), 0) << read_text(dir_ / "launch.log");
      for (pid_t pid : started_pids(read_text(dir_ / "launch.log")))
        EXPECT_NE(::kill(pid, 0), 0) << "service pid " << pid << " outlived its launcher";
    }
    if (HasFailure())
      std::printf("logs and outputs kept in %s\n", dir_.c_str());
    else
      fs::remove_all(dir_);
  }

  // The shipped configs, small camera, quick episodes, a proxy port of this test's own.
  void write_configs() {
    ASSERT_NO_FATAL_FAILURE(fsnav::testing::copy_shipped_config(config_));
    ASSERT_NO_FATAL_FAILURE(fsnav::testing::tune_for_a_test_stack(config_, dir_));
    edit_config(config_ / "eval.yaml", "max_steps: *[0-9]+", "max_steps: 150");
    edit_config(config_ / "eval.yaml", "gnuplot: *[^ #\n]+", "gnuplot: \"\"");
    edit_config(config_ / "eval.yaml", "map_command: *\\[[^\n]*\\]", "map_command: []");
    edit_config(config_ / "eval.yaml", "map3d_command: *\\[[^\n]*\\]", "map3d_command: []");
  }

  // The first short episodes the sim's sampler draws in a small generated building.
  void write_episodes() {
    const auto building = fsnav::sim_bridge::testing::small_generated_building("interop", 4);
    const auto written = fsnav::building::write_building(building, (dir_ / "buildings").string());
    ASSERT_TRUE(written) << written.error();
    std::ofstream out(dir_ / "episodes.jsonl"), warm_up(dir_ / "warm-up.jsonl");
    size_t count = 0;
    for (auto e : fsnav::sim_bridge::sample_episodes(building, fsnav::building::hm3d_categories(), 40, 3)) {
      if (count == kEpisodes) break;
      if (e.geodesic_m < 3.0 || e.geodesic_m > 8.0) continue;
      out << fsnav::episodes::to_json_line(e) << "\n";
      if (count++ > 0) continue;
      e.episode_id = kWarmUpEpisode;
      warm_up << fsnav::episodes::to_json_line(e) << "\n";
    }
    ASSERT_EQ(count, kEpisodes) << "the sampler drew too few short episodes";
  }

  std::unique_ptr<fsnav::Process> start(const std::string& program, std::vector<std::string> args,
                                        const std::string& out, const std::string& err) const {
    return std::make_unique<fsnav::Process>(
        fsnav::ProcessSpec{program, std::move(args), {}, (dir_ / out).string(), (dir_ / err).string()});
  }

  void start_stack() {
    launcher_ = start(kBin + "/fsnav-launch",
                      {"--domain", std::to_string(kDomain), "--config-dir", config_.string(), "--log-dir",
                       (dir_ / "logs").string(), "--lock-dir", (dir_ / "locks").string()},
                      "launch.log", "launch.log");
  }

  // The Fast DDS reader, and its wait for the writers of the three topics.
  void start_reader_and_wait_for_matches() {
    reader_ = start(kReader, {"--domain", std::to_string(kDomain), "--name", kReaderName}, "reader.jsonl", "reader.err");
    const bool matched = fsnav::wait_until(
        [&] {
          std::map<std::string, int> writers;
          for (const auto& line : json_lines(dir_ / "reader.jsonl"))
            if (line.value("event", "") == "matched") writers[line.value("topic", "")] = line.value("writers", 0);
          for (const auto& topic : kReaderTopics)
            if (writers[topic] < 1) return false;
          return true;
        },
        90s, 50ms);
    ASSERT_TRUE(matched) << "the Fast DDS reader did not match the stack's writers\nreader: "
                         << read_text(dir_ / "reader.jsonl") << read_text(dir_ / "reader.err")
                         << "\nlauncher: " << read_text(dir_ / "launch.log");
  }

  std::unique_ptr<fsnav::Process> start_eval(const std::string& episodes, const std::string& arms,
                                             const std::string& out) const {
    return start(kBin + "/fsnav-eval",
                 {"run", "--attach", std::to_string(kDomain), "--buildings", (dir_ / "buildings").string(),
                  "--episodes", (dir_ / episodes).string(), "--arms", arms, "--seed", "5", "--out",
                  (dir_ / out).string(), "--config-dir", config_.string(), "--timeout-s", "120"},
                 out + ".log", out + ".log");
  }

  // The reader has matched the stack's writers, but a writer matches the reader only once the
  // foreign reader's announcement has reached its own participant, and the clock is volatile:
  // on a fast machine a whole run of four episodes (half a second) passed before the sim's clock
  // writer had matched, and not one clock sample reached the reader. Warm-up episodes, each
  // waited for, until the reader has decoded a clock sample; the run's samples are the lines
  // after them.
  void warm_up_until_a_clock_is_decoded() {
    for (int attempt = 0; attempt < 20; ++attempt) {
      auto warm_up = start_eval("warm-up.jsonl", "reactive_only", "warm-up-" + std::to_string(attempt));
      ASSERT_EQ(warm_up->wait(120s).value_or(-1), 0) << read_text(dir_ / ("warm-up-" + std::to_string(attempt) + ".log"));
      const auto lines = json_lines(dir_ / "reader.jsonl");
      if (!of_topic(lines, "fsnav/sim/clock").empty()) {
        first_run_line_ = lines.size();
        return;
      }
    }
    FAIL() << "the reader decoded no clock sample in 20 warm-up episodes\n" << read_text(dir_ / "reader.jsonl");
  }

  // What the reader decoded since the warm-up, without the warm-up's results and traces.
  std::vector<json> run_lines() const {
    std::vector<json> lines = json_lines(dir_ / "reader.jsonl");
    lines.erase(lines.begin(), lines.begin() + static_cast<std::ptrdiff_t>(std::min(first_run_line_, lines.size())));
    std::erase_if(lines, [](const json& l) { return l.value("episode_id", "").find(kWarmUpEpisode) != std::string::npos; });
    return lines;
  }

  // `fsnav-spy list --json` on the domain, parsed.
  json spy_list() const {
    auto spy = start(kBin + "/fsnav-spy", {"--domain", std::to_string(kDomain), "list", "--json", "--wait", "3"},
                     "spy.json", "spy.err");
    const auto status = spy->wait(30s);
    EXPECT_EQ(status.value_or(-1), 0) << read_text(dir_ / "spy.err");
    return json::parse(read_text(dir_ / "spy.json"), nullptr, false);
  }

  std::string reader_guid_prefix() const {
    for (const auto& line : json_lines(dir_ / "reader.jsonl"))
      if (line.value("event", "") == "participant") return line.value("guid_prefix", "");
    return "";
  }

  fs::path dir_ = fs::temp_directory_path() / ("fsnav-interop-" + std::to_string(::getpid()));
  fs::path config_ = dir_ / "config";
  std::unique_ptr<fsnav::Process> launcher_, reader_, eval_;
  size_t first_run_line_ = 0;
};

void expect_rising_clock(const std::vector<json>& clocks, size_t episodes) {
  ASSERT_GE(clocks.size(), 10u) << "too few clock samples decoded";
  size_t rises = 0, resets = 0;
  for (size_t i = 1; i < clocks.size(); ++i) {
    const double before = clocks[i - 1]["sim_time_s"], now = clocks[i]["sim_time_s"];
    rises += now > before;
    resets += now < before;  // the sim's clock starts at 0 with each episode
  }
  EXPECT_GE(rises, clocks.size() / 2) << "the decoded clock does not rise";
  EXPECT_LT(resets, episodes) << "the decoded clock falls more often than episodes start";
}

// `records` in the order the run wrote them. The reader waits until it has matched the stack's
// writers, but a writer matches the reader only when the foreign reader's announcement reaches
// its own participant, and the trace topic is volatile: the run's first episode may pass before
// the base's trace writer has matched (seen in session 14, once the base's first steps got
// faster: 245 traces decoded, none of the first episode). Only the first episode may be missing;
// a gap anywhere later is a loss.
void expect_traces_of_the_run(const std::vector<json>& traces, const std::vector<fsnav::eval::EpisodeRecord>& records) {
  std::map<std::string, std::vector<long>> steps_of;  // "<arm>/<episode>" -> decoded steps in order
  for (const auto& t : traces) steps_of[t["episode_id"].get<std::string>()].push_back(t["step"].get<long>());
  for (size_t i = 0; i < records.size(); ++i) {
    const auto& r = records[i];
    if (i == 0 && !steps_of.count(r.key())) continue;  // before the trace writer matched the reader
    ASSERT_TRUE(steps_of.count(r.key())) << "no step trace carries " << r.key();
    const auto& steps = steps_of[r.key()];
    EXPECT_TRUE(std::is_sorted(steps.begin(), steps.end())) << r.key() << ": steps out of order";
    EXPECT_LE(steps.back(), r.steps) << r.key();
  }
  for (const auto& [id, steps] : steps_of) {
    const bool of_the_run = std::any_of(records.begin(), records.end(), [&](const auto& r) { return r.key() == id; });
    EXPECT_TRUE(of_the_run) << "step traces with the id " << id << ", no <arm>/<episode> of the run";
  }
}

void expect_result_equals_record(const json& result, const fsnav::eval::EpisodeRecord& r) {
  SCOPED_TRACE(r.key());
  EXPECT_EQ(result["arm"], r.arm);
  EXPECT_EQ(result["success"], r.success);
  EXPECT_DOUBLE_EQ(result["spl"].get<double>(), r.spl);
  EXPECT_EQ(result["steps"].get<long>(), r.steps);
  EXPECT_DOUBLE_EQ(result["path_length_m"].get<double>(), r.path_length_m);
  EXPECT_DOUBLE_EQ(result["geodesic_m"].get<double>(), r.geodesic_m);
  EXPECT_EQ(static_cast<fsnav::eval::FailureClass>(result["failure_class"].get<int>()), r.failure);
  EXPECT_EQ(result["success_rule"].get<int>() == 0 ? fsnav::eval::kRuleViewPoint : fsnav::eval::kRuleFootprint,
            r.success_rule);
  const json& c = result["counters"];
  EXPECT_EQ(c["calls"].get<long>(), r.counters.calls);
  EXPECT_EQ(c["image_calls"].get<long>(), r.counters.image_calls);
  EXPECT_DOUBLE_EQ(c["think_s"].get<double>(), r.counters.think_s);
  EXPECT_EQ(c["gate_calls"].get<long>(), r.counters.gate_calls);
  EXPECT_EQ(c["triggers"].get<long>(), r.counters.triggers);
  EXPECT_EQ(c["fallbacks"].get<long>(), r.counters.fallbacks);
  ASSERT_TRUE(r.end.has_value());
  EXPECT_DOUBLE_EQ(result["dts_m"].get<double>(), r.end->dts_m);
  EXPECT_DOUBLE_EQ(result["end_pose"]["x"].get<double>(), r.end->pose[0]);
  EXPECT_DOUBLE_EQ(result["end_pose"]["y"].get<double>(), r.end->pose[1]);
  EXPECT_DOUBLE_EQ(result["end_pose"]["yaw"].get<double>(), r.end->pose[2]);
  EXPECT_EQ(result["end_floor"].get<int>(), r.end->floor);
  const double goal_distance = result["goal_distance_m"];
  if (goal_distance < 0)
    EXPECT_TRUE(std::isinf(r.end->goal_distance_m));  // the sim's -1: no goal box on that floor
  else
    EXPECT_DOUBLE_EQ(goal_distance, r.end->goal_distance_m);
}

TEST_F(FastddsReader, DecodesTheLiveStackAsFsnavEvalRecordsItAndTheSpyNamesIt) {
  start_stack();
  ASSERT_NO_FATAL_FAILURE(start_reader_and_wait_for_matches());
  ASSERT_NO_FATAL_FAILURE(warm_up_until_a_clock_is_decoded());
  eval_ = start_eval("episodes.jsonl", kArms, "eval");

  // While the episodes run: the spy names the foreign participant.
  const json listed = spy_list();
  ASSERT_TRUE(listed.is_object()) << read_text(dir_ / "spy.json");
  const std::string prefix = reader_guid_prefix();
  ASSERT_EQ(prefix.size(), 24u) << read_text(dir_ / "reader.jsonl");
  json foreign;
  for (const auto& p : listed["participants"])
    if (p.value("guid_prefix", "") == prefix) foreign = p;
  ASSERT_TRUE(foreign.is_object()) << "the spy does not list the Fast DDS participant " << prefix << "\n" << listed.dump(2);
  EXPECT_EQ(foreign["vendor"], "eProsima Fast DDS");
  EXPECT_EQ(foreign["name"], kReaderName);
  EXPECT_EQ(foreign["service"], "");
  EXPECT_EQ(foreign["description"],
            std::string("eProsima Fast DDS participant \"") + kReaderName + "\", guid prefix " + prefix);

  const auto status = eval_->wait(300s);
  ASSERT_TRUE(status.has_value()) << "fsnav-eval did not finish\n" << read_text(dir_ / "eval.log");
  ASSERT_EQ(*status, 0) << read_text(dir_ / "eval.log");
  const auto records = fsnav::eval::load_results((dir_ / "eval" / "episodes.jsonl").string()).records;
  ASSERT_EQ(records.size(), kEpisodes * kArmCount);
  for (const auto& r : records) ASSERT_TRUE(r.ok()) << r.key() << ": " << r.error;

  // The last result reaches the reader a moment after fsnav-eval has it.
  const auto results_decoded = [&] { return of_topic(run_lines(), "fsnav/episode/result"); };
  EXPECT_TRUE(fsnav::wait_until([&] { return results_decoded().size() >= records.size(); }, 30s, 50ms));
  EXPECT_EQ(reader_->stop(), 0) << read_text(dir_ / "reader.err");
  const auto lines = run_lines();

  expect_rising_clock(of_topic(lines, "fsnav/sim/clock"), records.size());
  expect_traces_of_the_run(of_topic(lines, "fsnav/trace/step"), records);
  std::map<std::string, json> result_of;
  for (const auto& result : of_topic(lines, "fsnav/episode/result"))
    result_of[result["episode_id"].get<std::string>()] = result;
  EXPECT_EQ(result_of.size(), records.size());
  for (const auto& r : records) {
    ASSERT_TRUE(result_of.count(r.key())) << "the reader decoded no result for " << r.key();
    expect_result_equals_record(result_of[r.key()], r);
  }
}

}  // namespace
