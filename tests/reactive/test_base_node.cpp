// The base's DDS adapter in the test's own process (domains 114-116), driven tick by tick: it
// answers a step with its action once both halves are in, answers a re-sent step again
// without running it again, runs no step before the sim's clock, and writes the episode's log
// when it finishes. tests/reactive/test_service.cpp runs the same through the process.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <optional>

#include "support/temp_dir.hpp"
#include "fsnav/common/config.hpp"
#include "fsnav/common/dds/reader.hpp"
#include "fsnav/common/dds/writer.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/episode_log/episode_log.hpp"
#include "fsnav/reactive_base/base_node.hpp"
#include "step_samples.hpp"
#include "synthetic_world.hpp"

namespace fsnav::reactive_base {
namespace {

using namespace std::chrono_literals;

// One domain per test: CTest runs the tests of this file side by side under -j.
constexpr int kStepsDomain = 114;
constexpr int kClockDomain = 115;
constexpr int kLogDomain = 116;

ReactiveConfig shipped_config() {
  return load_reactive_config(Config::load(std::string(FSNAV_SOURCE_DIR) + "/config/reactive_base.yaml"));
}

// A BaseNode and the sim's side of the lock-step, in a synthetic 8 m room.
class BaseNodeUnderTest {
 public:
  explicit BaseNodeUnderTest(int domain, const std::string& episode_log_dir = "")
      : base_participant_(domain, "reactive_base"),
        base_(base_participant_, shipped_config(), episode_log_dir),
        participant_(domain, "test_base_node"),
        specs_(participant_, topics::kEpisodeSpec),
        observations_(participant_, topics::kObservation),
        frames_(participant_, topics::kPerception),
        clock_(participant_, topics::kClock),
        actions_(participant_, topics::kAction),
        traces_(participant_, topics::kStepTrace),
        world_(8.0) {}

  bool ready() {
    return observations_.wait_for_readers(1, 10s) && frames_.wait_for_readers(1, 5s) &&
           specs_.wait_for_readers(1, 5s) && clock_.wait_for_readers(1, 5s) && actions_.wait_for_writers(1, 5s) &&
           traces_.wait_for_writers(1, 5s);
  }

  void start_episode(const std::string& id) {
    episode_id_ = id;
    dds::Sample<fsnav_msg_EpisodeSpec> episode;
    dds::assign(episode->episode_id, id);
    dds::assign(episode->goal_category, "chair");
    episode->max_steps = 500;
    specs_.write(episode);
  }

  void send_clock() {
    dds::Sample<fsnav_msg_Clock> clock;
    clock->real_time = false;
    clock_.write(clock);
  }

  void send_step(int step) {
    auto obs = testing::observation_of(episode_id_, step, pose_, cam_, world_);
    auto frame = testing::frame_of(episode_id_, step);
    observations_.write(obs);
    frames_.write(frame);
  }

  // Ticks the base until an action of `step` arrives or `limit` has passed.
  std::optional<dds::Sample<fsnav_msg_Action>> action_for(int step, std::chrono::milliseconds limit = 10s) {
    const auto until = std::chrono::steady_clock::now() + limit;
    while (std::chrono::steady_clock::now() < until) {
      base_.tick();
      for (auto& a : actions_.take_all()) {
        if (a.data->step == step) return std::move(a.data);
      }
    }
    return std::nullopt;
  }

  // Ticks the base until a trace of `step` arrives or `limit` has passed; counts the traces
  // of every step seen so far.
  int traces_of(int step, std::chrono::milliseconds limit = 0ms) {
    const auto until = std::chrono::steady_clock::now() + limit;
    auto seen = [&] { return static_cast<int>(std::count(traces_seen_.begin(), traces_seen_.end(), step)); };
    do {
      base_.tick();
      for (auto& t : traces_.take_all()) traces_seen_.push_back(t.data->step);
    } while (seen() == 0 && std::chrono::steady_clock::now() < until);
    return seen();
  }

  void apply(ActionKind action) { world_.apply(action, pose_, collisions_); }
  BaseNode& base() { return base_; }

 private:
  dds::Participant base_participant_;
  BaseNode base_;
  dds::Participant participant_;
  dds::Writer<fsnav_msg_EpisodeSpec> specs_;
  dds::Writer<fsnav_msg_Observation> observations_;
  dds::Writer<fsnav_msg_PerceptionFrame> frames_;
  dds::Writer<fsnav_msg_Clock> clock_;
  dds::Reader<fsnav_msg_Action> actions_;
  dds::Reader<fsnav_msg_StepTrace> traces_;
  testing::SyntheticWorld world_;
  std::string episode_id_;
  const CameraModel cam_ = testing::test_camera();
  Pose3 pose_{4, 4, 0, 0};
  uint64_t collisions_ = 0;
  std::vector<long> traces_seen_;
};

TEST(BaseNode, AnswersEachStepAndAStepSentAgainIsAnsweredAgainNotRunAgain) {
  BaseNodeUnderTest t(kStepsDomain);
  ASSERT_TRUE(t.ready()) << "the test's endpoints never matched the base's";
  t.start_episode("node:0");
  t.send_clock();
  t.send_step(0);
  auto first = t.action_for(0);
  ASSERT_TRUE(first) << "no action for step 0";
  EXPECT_STREQ((*first)->episode_id, "node:0");
  EXPECT_EQ((*first)->kind, fsnav_msg_ACTION_TURN_LEFT);  // the initial scan
  t.send_step(0);
  auto again = t.action_for(0);
  ASSERT_TRUE(again) << "a step sent again got no answer";
  EXPECT_EQ((*again)->kind, (*first)->kind);
  t.apply(ActionKind::TurnLeft);
  t.send_step(1);
  ASSERT_TRUE(t.action_for(1)) << "no action for step 1";
  EXPECT_EQ(t.traces_of(1, 10s), 1);
  EXPECT_EQ(t.traces_of(0), 1) << "step 0 was run more than once";
}

TEST(BaseNode, NoStepRunsBeforeTheSimClockIsKnown) {
  BaseNodeUnderTest t(kClockDomain);
  ASSERT_TRUE(t.ready()) << "the test's endpoints never matched the base's";
  t.start_episode("node:clock");
  t.send_step(0);
  EXPECT_FALSE(t.action_for(0, 1s)) << "step 0 ran before the sim's mode was known";
  t.send_clock();
  t.send_step(0);  // the sim's re-send
  EXPECT_TRUE(t.action_for(0)) << "no action for step 0 once the clock came";
}

TEST(BaseNode, FinishingWritesTheRunningEpisodesLog) {
  const fsnav::testing::TempDir logs("base-node-episode-logs");
  BaseNodeUnderTest t(kLogDomain, logs.str());
  ASSERT_TRUE(t.ready()) << "the test's endpoints never matched the base's";
  t.start_episode("node:log");
  t.send_clock();
  t.send_step(0);
  ASSERT_TRUE(t.action_for(0)) << "no action for step 0";
  const auto dir = logs.path() / episode_log::episode_log_dirname("node:log");
  EXPECT_FALSE(std::filesystem::exists(dir)) << "the log is written once, when the episode ends";
  t.base().finish();
  const auto log = episode_log::read_episode_log(dir.string());
  ASSERT_TRUE(log) << log.error();
  EXPECT_EQ(log->episode_id, "node:log");
  EXPECT_EQ(log->end, "shutdown");
}

}  // namespace
}  // namespace fsnav::reactive_base
