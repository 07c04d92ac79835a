// The reactive_base process on its own DDS domain (110-113): it answers each lock-step with the
// action of that step, without waiting, when no gate and no deliberator are present; a step the
// sim sends again is answered again, not run again; no step runs before the sim's clock is known,
// and how long it waits for a gate verdict follows that clock (real time or fast mode).
#include <gtest/gtest.h>

#include <chrono>
#include <optional>
#include <thread>

#include "fsnav/common/dds/reader.hpp"
#include "fsnav/common/dds/request_reply.hpp"
#include "fsnav/common/dds/writer.hpp"
#include "fsnav/common/process.hpp"
#include "fsnav/common/topics.hpp"
#include "step_samples.hpp"
#include "synthetic_world.hpp"

namespace fsnav {
namespace {

using namespace std::chrono_literals;

// A reactive_base process and the sim's side of the lock-step, in a synthetic 8 m room.
class BaseUnderTest {
 public:
  explicit BaseUnderTest(int domain)
      : base_(spec(domain)),
        participant_(domain, "test_reactive_service"),
        specs_(participant_, topics::kEpisodeSpec),
        observations_(participant_, topics::kObservation),
        frames_(participant_, topics::kPerception),
        actions_(participant_, topics::kAction),
        traces_(participant_, topics::kStepTrace),
        clock_(participant_, topics::kClock),
        world_(8.0) {}

  bool ready() {
    return observations_.wait_for_readers(1, 15s) && frames_.wait_for_readers(1, 5s) &&
           specs_.wait_for_readers(1, 5s) && clock_.wait_for_readers(1, 5s) && actions_.wait_for_writers(1, 5s) &&
           traces_.wait_for_writers(1, 5s);
  }

  // The spec, then the sim's clock (fast mode unless `real_time`; none for nullopt).
  void start_episode(const std::string& id = "svc:0", bool slow_layer = false,
                     std::optional<bool> real_time = false) {
    episode_id_ = id;
    dds::Sample<fsnav_msg_EpisodeSpec> episode;
    dds::assign(episode->episode_id, id);
    dds::assign(episode->goal_category, "chair");
    episode->max_steps = 500;
    episode->ablation.slow_layer = slow_layer;
    specs_.write(episode);
    if (real_time) send_clock(*real_time);
  }

  // What the sim publishes before each step.
  void send_clock(bool real_time) {
    dds::Sample<fsnav_msg_Clock> clock;
    clock->real_time = real_time;
    clock_.write(clock);
  }

  // `detection`: a chair box in the frame (the base asks the gate about it when one is there).
  void send_step(int step, bool detection = false) {
    auto obs = reactive_base::testing::observation_of(episode_id_, step, pose_, cam_, world_);
    auto frame = reactive_base::testing::frame_of(episode_id_, step);
    if (detection) {
      dds::resize_sequence(frame->detections, 1);
      auto& d = frame->detections._buffer[0];
      dds::assign(d.category, "chair");
      d.score = 0.9f;
      d.box = fsnav_msg_BoundingBox{70, 50, 90, 70};  // on the wall ahead: depth in the box
      d.median_depth_m = 4.0f;
    }
    observations_.write(obs);
    frames_.write(frame);
  }

  // The step, sent again every 250 ms until the base answers it, as the sim does: the spec and
  // the clock are state and may reach the base after the step's first copy.
  std::optional<dds::Sample<fsnav_msg_Action>> answered(int step, bool detection = false) {
    const auto until = std::chrono::steady_clock::now() + 10s;
    while (std::chrono::steady_clock::now() < until) {
      send_step(step, detection);
      if (auto action = action_for(step, 250ms)) return action;
    }
    return std::nullopt;
  }

  std::optional<dds::Sample<fsnav_msg_Action>> action_for(int step, std::chrono::milliseconds wait = 10s) {
    const auto until = std::chrono::steady_clock::now() + wait;
    while (std::chrono::steady_clock::now() < until) {
      actions_.wait(100ms);
      for (auto& a : actions_.take_all()) {
        if (a.data->step == step) return std::move(a.data);
      }
    }
    return std::nullopt;
  }

  // Step traces for `step` published so far: one per time the base ran that step.
  int traces_of(int step) {
    for (auto& t : traces_.take_all()) traces_seen_.push_back(t.data->step);
    return static_cast<int>(std::count(traces_seen_.begin(), traces_seen_.end(), step));
  }

  void apply(reactive_base::ActionKind action) { world_.apply(action, pose_, collisions_); }
  int stop() { return base_.stop(); }

 private:
  static ProcessSpec spec(int domain) {
    ProcessSpec s;
    s.program = std::string(FSNAV_BIN_DIR) + "/reactive_base";
    s.args = {"--domain", std::to_string(domain), "--config-dir", std::string(FSNAV_SOURCE_DIR) + "/config",
              "--log-level", "warn"};
    return s;
  }

  Process base_;
  dds::Participant participant_;
  dds::Writer<fsnav_msg_EpisodeSpec> specs_;
  dds::Writer<fsnav_msg_Observation> observations_;
  dds::Writer<fsnav_msg_PerceptionFrame> frames_;
  dds::Reader<fsnav_msg_Action> actions_;
  dds::Reader<fsnav_msg_StepTrace> traces_;
  dds::Writer<fsnav_msg_Clock> clock_;
  reactive_base::testing::SyntheticWorld world_;
  std::string episode_id_ = "svc:0";
  const reactive_base::CameraModel cam_ = reactive_base::testing::test_camera();
  reactive_base::Pose3 pose_{4, 4, 0, 0};
  uint64_t collisions_ = 0;
  std::vector<long> traces_seen_;
};

TEST(ReactiveService, AnswersEachStepWithItsAction) {
  BaseUnderTest t(110);
  ASSERT_TRUE(t.ready()) << "reactive_base never matched the test's endpoints";
  t.start_episode();
  for (int step = 0; step < 3; ++step) {
    auto answer = t.answered(step);
    ASSERT_TRUE(answer) << "no action for step " << step;
    EXPECT_STREQ((*answer)->episode_id, "svc:0");
    EXPECT_EQ((*answer)->kind, fsnav_msg_ACTION_TURN_LEFT);  // the initial scan
    EXPECT_EQ((*answer)->stop_reason, fsnav_msg_STOP_NONE);
    t.apply(reactive_base::ActionKind::TurnLeft);
  }
  EXPECT_EQ(t.stop(), 0);
}

// The sim re-sends a step whose action it did not get within republish_s. Running the step
// again would advance the base twice for one step (the initial scan would end a turn early).
TEST(ReactiveService, AStepSentAgainIsAnsweredAgainNotRunAgain) {
  BaseUnderTest t(111);
  ASSERT_TRUE(t.ready()) << "reactive_base never matched the test's endpoints";
  t.start_episode();
  auto first = t.answered(0);
  ASSERT_TRUE(first) << "no action for step 0";
  t.send_step(0);
  auto again = t.action_for(0);
  ASSERT_TRUE(again) << "a step sent again got no answer";
  EXPECT_EQ((*again)->kind, (*first)->kind);
  t.apply(reactive_base::ActionKind::TurnLeft);
  ASSERT_TRUE(t.answered(1)) << "no action for step 1";
  // Traces are best effort: wait for step 1's; step 0's (a second one too, if it ran twice) came before it.
  const auto until = std::chrono::steady_clock::now() + 10s;
  while (t.traces_of(1) < 1 && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(20ms);
  EXPECT_EQ(t.traces_of(0), 1) << "step 0 was run more than once";
  EXPECT_EQ(t.traces_of(1), 1);
  EXPECT_EQ(t.stop(), 0);
}

// The Clock is a topic of its own and may match after the observations do. A step that comes
// before the sim's clock waits for it (the sim sends the step again), or a fast run would use
// the real-time limits for the slow layer.
TEST(ReactiveService, NoStepRunsBeforeTheSimClockIsKnown) {
  BaseUnderTest t(113);
  ASSERT_TRUE(t.ready()) << "reactive_base never matched the test's endpoints";
  t.start_episode("svc:0", false, std::nullopt);
  t.send_step(0);
  EXPECT_FALSE(t.action_for(0, 1s)) << "step 0 ran before the sim's mode was known";
  t.send_clock(false);
  EXPECT_TRUE(t.answered(0)) << "no action for step 0 once the clock came (the sim re-sends it)";
  EXPECT_EQ(t.stop(), 0);
}

// A gate whose verdict (REJECT) comes after `delay`, past the real-time limit (500 ms) and well
// inside the fast-mode one (10 s).
class SlowGate {
 public:
  SlowGate(dds::Participant& participant, std::chrono::milliseconds delay)
      : replier_(participant, topics::kGateRequest, topics::kGateReply), delay_(delay) {}
  // The base's requester and this replier matched both ways, as the base's replier_present() needs.
  bool matched() { return replier_.requests().wait_for_writers(1, 15s) && replier_.replies().wait_for_readers(1, 5s); }

  // Answers requests until one has been answered or `limit` has passed; returns how many.
  int serve_one(std::chrono::milliseconds limit) {
    int answered = 0;
    const auto until = std::chrono::steady_clock::now() + limit;
    while (answered == 0 && std::chrono::steady_clock::now() < until) {
      replier_.requests().wait(50ms);
      for (auto& r : replier_.take_requests()) {
        std::this_thread::sleep_for(delay_);
        dds::Sample<fsnav_msg_GateReply> reply;
        dds::assign(reply->episode_id, r.data->episode_id);
        reply->step = r.data->step;
        reply->candidate_id = r.data->candidate_id;
        reply->verdict = fsnav_msg_GATE_REJECT;
        replier_.reply(*r.data, *reply);
        ++answered;
      }
    }
    return answered;
  }

 private:
  dds::Replier<fsnav_msg_GateRequest, fsnav_msg_GateReply> replier_;
  std::chrono::milliseconds delay_;
};

// In fast mode model latency is modelled time: a verdict that takes longer than the real-time
// limit on a loaded machine must still count, or the run would depend on the load.
TEST(ReactiveService, GateWaitFollowsTheSimClock) {
  BaseUnderTest t(112);
  dds::Participant gate_participant(112, "test_slow_gate");
  SlowGate gate(gate_participant, 800ms);
  ASSERT_TRUE(t.ready()) << "reactive_base never matched the test's endpoints";
  ASSERT_TRUE(gate.matched()) << "reactive_base never matched the gate";
  std::this_thread::sleep_for(200ms);  // the base's side of the match, which the test cannot see
  for (const bool real_time : {false, true}) {
    const std::string id = real_time ? "svc:real-time" : "svc:fast";
    t.start_episode(id, true, real_time);
    int asked = 0;  // step 0 again until the base asks (its spec and clock may come after the step)
    for (const auto until = std::chrono::steady_clock::now() + 10s; asked == 0 && std::chrono::steady_clock::now() < until;) {
      t.send_step(0, true);
      asked = gate.serve_one(250ms);
    }
    EXPECT_EQ(asked, 1) << id << ": the base asked the gate";
    auto action = t.action_for(0);
    ASSERT_TRUE(action) << id << ": no action for step 0";
    const fsnav_msg_EpisodeCounters& c = (*action)->counters;
    EXPECT_EQ(c.gate_calls, 1u) << id;
    EXPECT_EQ(c.gate_vetoes, real_time ? 0u : 1u) << id << ": the late REJECT counts only in fast mode";
    EXPECT_EQ(c.gate_fail_open, real_time ? 1u : 0u) << id << ": in real time the late verdict fails open";
  }
  EXPECT_EQ(t.stop(), 0);
}

}  // namespace
}  // namespace fsnav
