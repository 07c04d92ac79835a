// A second look: an instance the gate vetoed while the model was unsure, and the detector was
// confident of, is walked up to and asked about once more, from closer; a sure veto, a veto of
// a weak detection, or an acceptance, owes none.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/gate_ledger.hpp"
#include "fsnav/reactive_base/reactive_base.hpp"
#include "gate_sighting.hpp"
#include "shipped_config.hpp"
#include "synthetic_world.hpp"

namespace fsnav::reactive_base {
namespace {

using testing::Box;
using testing::SyntheticWorld;

// ---------------------------------------------------------------- the ledger

using testing::Sighting;
using testing::sighting;

void ask(GateLedger& ledger, const Sighting& s, uint32_t id, const GateAnswer& answer, int floor = 0) {
  const LedgerDecision d = ledger.rule(floor, s.evidence);
  ASSERT_EQ(d.ruling, GateRuling::Ask) << d.why;
  ledger.asked(d, id, floor, s.points, s.evidence);
  EXPECT_FALSE(ledger.second_look_near(floor, s.evidence.position)) << "not while a verdict is outstanding";
  ASSERT_TRUE(ledger.settle(id, answer));
}

TEST(SecondLook, AnUnsureVetoOwesOneLookFromCloserWhoseVerdictStands) {
  const GateConfig config = testing::shipped_config().gate;
  ASSERT_DOUBLE_EQ(config.second_look_below, 0.8);
  ASSERT_DOUBLE_EQ(config.second_look_closer_m, 0.5);
  GateLedger ledger(config);
  ask(ledger, sighting(4.0, 0.0, {0.0, 0.0}), 1, {GateOutcome::Rejected, 0.65});
  const auto look = ledger.second_look_near(0, {1.0, 0.0});
  ASSERT_TRUE(look);
  EXPECT_NEAR(look->position.x(), 4.05, 0.05);
  EXPECT_NEAR(look->vetoed_from_m, 4.05, 0.05);
  EXPECT_TRUE(ledger.second_look_due(look->entry));
  // Dropped from where it was vetoed; 0.6 m nearer is the second look (a sure veto needs 1 m).
  EXPECT_EQ(ledger.rule(0, sighting(4.0, 0.0, {0.3, 0.0}).evidence).ruling, GateRuling::Drop);
  const Sighting nearer = sighting(4.0, 0.0, {0.6, 0.0});
  EXPECT_EQ(ledger.rule(0, nearer.evidence).why, "second look");
  ask(ledger, nearer, 2, {GateOutcome::Rejected, 0.62});
  EXPECT_FALSE(ledger.second_look_due(look->entry)) << "one second look, however unsure its veto";
  EXPECT_FALSE(ledger.second_look_near(0, {1.0, 0.0}));
  EXPECT_EQ(ledger.rule(0, sighting(4.0, 0.0, {1.0, 0.0}).evidence).ruling, GateRuling::Drop);
}

TEST(SecondLook, ASureVetoAWeakDetectionAnAcceptanceAndAFailOpenOweNone) {
  GateLedger ledger(testing::shipped_config().gate);
  ask(ledger, sighting(4.0, 0.0, {0.0, 0.0}), 1, {GateOutcome::Rejected, 0.9});
  ask(ledger, sighting(0.0, 4.0, {0.0, 0.0}), 2, {GateOutcome::Accepted, 0.6});
  ask(ledger, sighting(-4.0, 0.0, {0.0, 0.0}), 3, {GateOutcome::FailOpen, 0.0});
  ask(ledger, sighting(0.0, -4.0, {0.0, 0.0}), 4, GateOutcome::Rejected);  // no confidence given: sure
  ASSERT_DOUBLE_EQ(testing::shipped_config().gate.second_look_min_score, 0.6);
  ask(ledger, sighting(4.0, 4.0, {0.0, 0.0}, 40, 0.55), 5, {GateOutcome::Rejected, 0.65});  // a weak detection
  EXPECT_FALSE(ledger.second_look_near(0, {0.0, 0.0}));
}

// A reply whose confidence is no probability (a malformed sample) does not make a veto unsure.
TEST(SecondLook, AConfidenceThatIsNoProbabilityIsNoDoubt) {
  GateLedger ledger(testing::shipped_config().gate);
  ask(ledger, sighting(4.0, 0.0, {0.0, 0.0}), 1, {GateOutcome::Rejected, std::nan("")});
  ask(ledger, sighting(0.0, 4.0, {0.0, 0.0}), 2, {GateOutcome::Rejected, -0.5});
  ask(ledger, sighting(-4.0, 0.0, {0.0, 0.0}), 3, {GateOutcome::Rejected, -INFINITY});
  EXPECT_FALSE(ledger.second_look_near(0, {0.0, 0.0}));
  ask(ledger, sighting(0.0, -4.0, {0.0, 0.0}), 4, {GateOutcome::Rejected, 0.0});
  EXPECT_TRUE(ledger.second_look_near(0, {0.0, 0.0})) << "0 is a probability: the most unsure veto";
}

TEST(SecondLook, IsOfferedOnlyNearOnItsFloorAndEndsWhenGivenUp) {
  GateConfig config = testing::shipped_config().gate;
  GateLedger ledger(config);
  ask(ledger, sighting(4.0, 0.0, {0.0, 0.0}), 1, {GateOutcome::Rejected, 0.7});
  EXPECT_FALSE(ledger.second_look_near(1, {3.0, 0.0})) << "another floor";
  EXPECT_FALSE(ledger.second_look_near(0, {4.0 + config.second_look_within_m + 0.5, 0.0})) << "too far";
  const auto look = ledger.second_look_near(0, {3.0, 0.0});
  ASSERT_TRUE(look);
  ledger.give_up_second_look(look->entry);
  EXPECT_FALSE(ledger.second_look_near(0, {3.0, 0.0}));
  EXPECT_EQ(ledger.rule(0, sighting(4.0, 0.0, {0.6, 0.0}).evidence).ruling, GateRuling::Drop)
      << "given up: the sure margin again";

  config.second_look_below = 0;  // off
  GateLedger off(config);
  ask(off, sighting(4.0, 0.0, {0.0, 0.0}), 1, {GateOutcome::Rejected, 0.61});
  EXPECT_FALSE(off.second_look_near(0, {3.0, 0.0}));
}

TEST(SecondLook, ItsSettingsAreValidatedAtStart) {
  std::string error = testing::refusal_with("second_look_below: 0.8 ", "second_look_below: 1.5 ");
  EXPECT_NE(error.find("gate.second_look_below"), std::string::npos) << "accepted 1.5: " << error;
  error = testing::refusal_with("second_look_min_score: 0.6 ", "second_look_min_score: 2 ");
  EXPECT_NE(error.find("gate.second_look_min_score"), std::string::npos) << "accepted 2: " << error;
  error = testing::refusal_with("second_look_max_steps: 30 ", "second_look_max_steps: 0 ");
  EXPECT_NE(error.find("gate.second_look_max_steps"), std::string::npos) << "accepted 0 steps: " << error;
}

// ---------------------------------------------------------------- the base

// A chair 3.4 m ahead of the robot in an open room; the gate vetoes its first request with
// `first_confidence` and accepts any later one. Returns the robot's distance to the chair when
// it was asked a second time, or nothing within `steps`.
struct VetoRun {
  std::optional<double> second_request_from_m;
  int steps_in_goal_mode_before_it = 0;
  size_t goal_points = 0;
};
VetoRun run_with_a_veto(double first_confidence, int steps) {
  SyntheticWorld world(10.0);
  world.set_goal("chair", Box{5.5, 3.8, 5.9, 4.2, 0.8});
  EpisodeContext episode;
  episode.episode_id = "test:second-look";
  episode.goal_category = "chair";
  ReactiveBase base(testing::shipped_config(), episode);
  base.set_gate_present(true);
  const CameraModel camera = testing::test_camera();
  Pose3 pose{2.3, 4.0, 0, 0};
  uint64_t collisions = 0;
  std::vector<uint16_t> depth;
  const std::vector<uint8_t> rgb = testing::grey_jpeg(160, 120);
  int requests = 0;
  VetoRun run;
  for (long step = 0; step < steps && !run.second_request_from_m; ++step) {
    const PerceptionOutput out = base.perceive(world.step_input(camera, pose, step, collisions, rgb, depth));
    for (const GateCandidate& c : out.gate_requests) {
      if (++requests == 1) {
        base.resolve_gate(c.candidate_id, {GateOutcome::Rejected, first_confidence});
        continue;
      }
      run.second_request_from_m = std::hypot(5.5 - pose.x, 4.0 - pose.y);
      base.resolve_gate(c.candidate_id, {GateOutcome::Accepted, 0.9});
    }
    const Decision d = base.decide();
    if (requests >= 1 && !run.second_request_from_m && d.trace.mode == ControlMode::Goal) {
      ++run.steps_in_goal_mode_before_it;
    }
    world.apply(d.action, pose, collisions);
  }
  run.goal_points = base.current_floor().goals.point_count();
  return run;
}

TEST(SecondLook, TheRobotWalksUpToAnUnsurelyVetoedObjectAndAsksAgain) {
  const VetoRun unsure = run_with_a_veto(0.65, 60);
  ASSERT_TRUE(unsure.second_request_from_m) << "never asked again";
  EXPECT_LE(*unsure.second_request_from_m, 3.2 - testing::shipped_config().gate.second_look_closer_m + 0.05);
  EXPECT_GT(unsure.steps_in_goal_mode_before_it, 0) << "it was walked up to";
  EXPECT_GT(unsure.goal_points, 0u) << "the second look's acceptance is fused";
}

TEST(SecondLook, ASureVetoIsNotWalkedUpTo) {
  const VetoRun sure = run_with_a_veto(0.9, 20);
  EXPECT_EQ(sure.steps_in_goal_mode_before_it, 0) << "it followed its frontiers";
}

}  // namespace
}  // namespace fsnav::reactive_base
