// Chaos: kill parts of a running stack, or feed it garbage, and check that every episode
// still ends under the reactive base within its step bound, nothing is lost, and no
// process is orphaned (ChaosStack::TearDown checks every pid the launcher started).
#include <cmath>
#include <limits>

#include "chaos_stack.hpp"
#include "fsnav/common/dds/writer.hpp"
#include "fsnav/common/wait.hpp"

namespace fsnav_chaos {
namespace {

constexpr int kMaxSteps = 200;

void expect_finished(const fsnav::eval::EpisodeOutcome& outcome) {
  EXPECT_TRUE(outcome.error.empty()) << outcome.error;
  EXPECT_GT(outcome.steps, 0);
  EXPECT_LE(outcome.steps, kMaxSteps);
}

// How many slow-layer decisions of the episode ended in the base for `cause`.
long cause_count(const fsnav::eval::EpisodeOutcome& outcome, const std::string& cause) {
  const auto it = outcome.counters.fallback_causes.find(cause);
  return it == outcome.counters.fallback_causes.end() ? 0 : it->second;
}

class Chaos : public ChaosStack {
 protected:
  // Waits until the launcher has restarted `service` (a new pid that is alive).
  bool restarted(const std::string& service, pid_t old_pid) {
    const auto until = std::chrono::steady_clock::now() + 20000ms;
    while (std::chrono::steady_clock::now() < until) {
      launcher_->supervise();
      const pid_t now = pid_of(service);
      if (now > 0 && now != old_pid && pid_alive(now)) return true;
      std::this_thread::sleep_for(50ms);
    }
    return false;
  }

  // Waits until the restarted `service` has seen the others again: a "sees all" line after its
  // last start line (each start appends to the log); discovery is mutual, so they see it too.
  // Not "the second sees all": a service killed before it had seen everyone wrote only one.
  bool rediscovered(const std::string& service) {
    const fs::path log = dir_ / "logs" / (service + ".log");
    return fsnav::wait_until(
        [&] {
          launcher_->supervise();
          const std::string text = read_text(log);
          const auto last_start = text.rfind(service + " started: pid ");
          return last_start != std::string::npos && text.find("sees all ", last_start) != std::string::npos;
        },
        20000ms, 50ms);
  }

  // Kills `service` with SIGKILL as soon as the base asks for a deliberation.
  std::function<void()> kill_at_first_trigger(const std::string& service, bool& killed) {
    return [this, service, &killed] {
      if (!wait_for_trigger(120000ms)) return;
      killed = ::kill(pid_of(service), SIGKILL) == 0;
    };
  }
};

TEST_F(Chaos, DeliberatorKilledMidDeliberationFallsBackAndIsServedAgainAfterRestart) {
  ASSERT_NO_FATAL_FAILURE(start(21));
  const pid_t first = pid_of("deliberator");
  bool killed = false;
  const auto outcome = run(0, "always_deliberate", kMaxSteps, kill_at_first_trigger("deliberator", killed));
  ASSERT_TRUE(killed) << "no deliberation happened";
  expect_finished(outcome);
  EXPECT_GE(cause_count(outcome, "deliberator_lost"), 1) << "the record must say the deliberator was lost";

  ASSERT_TRUE(restarted("deliberator", first));
  ASSERT_TRUE(rediscovered("deliberator"));
  const auto later = run(1, "always_deliberate", 150);
  expect_finished(later);
  ASSERT_GT(later.counters.triggers, 0) << "the later episode never asked for a deliberation";
  // The restarted process answered the later episode's triggers (its log names each decision).
  const std::string log = read_text(dir_ / "logs" / "deliberator.log");
  EXPECT_NE(log.find("episode always_deliberate/" + episodes_.at(1).episode_id + "/2 step "), std::string::npos)
      << "the restarted deliberator must serve later episodes";
}

// The slow layer switched on, but no deliberator runs at all: every trigger ends in the base,
// counted as no_deliberator, and no model call is made for deliberation.
TEST_F(Chaos, DeliberatorAbsentFromTheStartEveryTriggerEndsInTheBase) {
  ASSERT_NO_FATAL_FAILURE(
      start(28, {}, {"sim_bridge", "reactive_base", "memory_store", "verification_gate", "vlm_proxy"}));
  const auto outcome = run(0, "always_deliberate", kMaxSteps);
  expect_finished(outcome);
  ASSERT_GT(outcome.counters.triggers, 0) << "the episode never raised a trigger";
  EXPECT_EQ(outcome.counters.calls, 0);
  EXPECT_EQ(cause_count(outcome, "no_deliberator"), outcome.counters.triggers);
  EXPECT_EQ(outcome.counters.fallbacks, outcome.counters.triggers);
}

// No proxy from the start: the gate fails open, deliberations that need the model fall back
// as an outage, nothing hangs.
TEST_F(Chaos, ProxyAbsentFromTheStartGateAndDeliberatorFailOpen) {
  ASSERT_NO_FATAL_FAILURE(
      start(29, {}, {"sim_bridge", "reactive_base", "memory_store", "verification_gate", "deliberator"}));
  const auto outcome = run(0, "always_deliberate", kMaxSteps);
  expect_finished(outcome);
  EXPECT_EQ(outcome.counters.calls, 0);
  EXPECT_EQ(outcome.counters.gate_vetoes, 0);
  EXPECT_EQ(outcome.counters.gate_fail_open, outcome.counters.gate_calls);
  ASSERT_GT(outcome.counters.triggers, 0) << "the episode never raised a trigger";
  EXPECT_GE(cause_count(outcome, "outage"), 1);
  EXPECT_LE(outcome.counters.fallbacks, outcome.counters.triggers);
  EXPECT_EQ(cause_count(outcome, "no_deliberator") + cause_count(outcome, "deliberator_lost"), 0)
      << "the deliberator runs and answers; only its model is missing";
}

TEST_F(Chaos, ProxyKilledMakesGateAndDeliberatorFailOpenThenCallsResume) {
  ASSERT_NO_FATAL_FAILURE(start(22));
  const pid_t first = pid_of("vlm_proxy");
  bool killed = false;
  const auto outcome = run(0, "always_deliberate", kMaxSteps, kill_at_first_trigger("vlm_proxy", killed));
  ASSERT_TRUE(killed);
  expect_finished(outcome);
  EXPECT_GE(cause_count(outcome, "outage") + outcome.counters.gate_fail_open, 1);

  ASSERT_TRUE(restarted("vlm_proxy", first));
  ASSERT_TRUE(rediscovered("vlm_proxy"));
  const auto later = run(1, "always_deliberate", 150);
  expect_finished(later);
  EXPECT_GT(later.counters.calls + later.counters.gate_calls, 0) << "calls must resume after the restart";
}

TEST_F(Chaos, MemoryKilledDeliberationGoesTextOnlyOrDeclinesWithoutHang) {
  ASSERT_NO_FATAL_FAILURE(start(23));
  bool killed = false;
  const auto outcome = run(0, "always_deliberate", kMaxSteps, kill_at_first_trigger("memory_store", killed));
  ASSERT_TRUE(killed);
  expect_finished(outcome);
}

TEST_F(Chaos, GarbageRepliesEndInTheReactiveBase) {
  ASSERT_NO_FATAL_FAILURE(start(24, [](const fs::path& config) {
    edit_config(config / "vlm_sim.yaml", "malformed_rate: *[0-9.]+", "malformed_rate: 1.0");
  }));
  const auto outcome = run(0, "always_deliberate", kMaxSteps);
  expect_finished(outcome);
  EXPECT_GT(outcome.counters.calls, 0);
  EXPECT_GE(cause_count(outcome, "unparsable"), 1);
}

TEST_F(Chaos, BackendHangingPastTheWatchdogDisablesCallsForTheRun) {
  ASSERT_NO_FATAL_FAILURE(start(25, [](const fs::path& config) {
    edit_config(config / "vlm_sim.yaml", "sleep: *true", "sleep: false");  // modelled hang, no wall wait
    edit_config(config / "vlm_sim.yaml", "timeout_rate: *[0-9.]+", "timeout_rate: 1.0");
    edit_config(config / "vlm_sim.yaml", "timeout_s: *[0-9.]+", "timeout_s: 200");
  }));
  const auto outcome = run(0, "always_deliberate", kMaxSteps);
  expect_finished(outcome);
  // The decision whose call hung past 180 s ends in the base as a timeout; any later one of
  // the run is refused by the watchdog (an episode that finds its goal soon has none).
  ASSERT_GT(outcome.counters.triggers, 0) << "the episode never raised a trigger";
  EXPECT_GE(cause_count(outcome, "timeout") + cause_count(outcome, "watchdog"), 1);
  EXPECT_NE(read_text(dir_ / "logs" / "vlm_proxy.log").find("model calls disabled for the run"), std::string::npos)
      << "the proxy's watchdog must disable the run";
  EXPECT_LE(outcome.counters.calls, 2);
}

TEST_F(Chaos, FloodOfMalformedSamplesIsRejectedAndCounted) {
  ASSERT_NO_FATAL_FAILURE(start(26));
  fsnav::dds::Writer<fsnav_msg_Action> actions(*participant_, fsnav::topics::kAction);
  fsnav::dds::Writer<fsnav_msg_Trigger> triggers(*participant_, fsnav::topics::kTrigger);
  std::atomic<bool> stop{false};
  auto flood = [&] {
    for (int i = 0; !stop && i < 2000; ++i) {
      // Out-of-range enum values cannot even be sent: Cyclone's writer refuses them
      // (BAD_PARAMETER), so the garbage is in the values: foreign episodes, impossible
      // steps, NaN poses, floors that do not exist.
      fsnav::dds::Sample<fsnav_msg_Action> action;
      fsnav::dds::assign(action->episode_id, i % 2 ? "no-such-episode" : "");
      action->kind = fsnav_msg_ACTION_MOVE_FORWARD;
      action->step = -i;
      actions.write(action);
      fsnav::dds::Sample<fsnav_msg_Trigger> trigger;
      fsnav::dds::assign(trigger->request_id, "flood-" + std::to_string(i));
      fsnav::dds::assign(trigger->requester, "flood");
      trigger->kind = fsnav_msg_TRIGGER_DISTANT_FRONTIER;
      trigger->pose.x = std::nan("");
      trigger->pose.yaw = std::numeric_limits<double>::infinity();
      trigger->floor = -7;
      triggers.write(trigger);
      std::this_thread::sleep_for(2ms);
    }
  };
  const auto outcome = run(0, "full", kMaxSteps, flood);
  stop = true;
  expect_finished(outcome);

  // The sim counted what it ignored (its episode line ends "ignored actions N", N > 0);
  // the deliberator survived the garbage. The sim logs that line just after publishing the
  // result, so give the log a moment to get it.
  std::string sim_log;
  fsnav::wait_until([&] {
    sim_log = read_text(dir_ / "logs" / "sim_bridge.log");
    return sim_log.find("ignored actions ") != std::string::npos;
  }, 5000ms);
  const auto at = sim_log.find("ignored actions ");
  ASSERT_NE(at, std::string::npos);
  EXPECT_GT(std::stol(sim_log.substr(at + std::string("ignored actions ").size())), 0);
  EXPECT_TRUE(pid_alive(pid_of("deliberator")));
}

}  // namespace
}  // namespace fsnav_chaos
