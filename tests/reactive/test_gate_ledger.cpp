// The gate's verdict is kept per instance: the same evidence never asks again; each kind of
// new evidence (closer, another side, a clearly different box) does.
#include <gtest/gtest.h>

#include <cmath>

#include "fsnav/reactive_base/gate_ledger.hpp"
#include "gate_sighting.hpp"

namespace fsnav::reactive_base {
namespace {

GateConfig ledger_config() {
  GateConfig c;
  c.same_instance_radius_m = 0.5;
  c.reask_closer_m = 1.0;
  c.reask_bearing_rad = 0.785;
  c.reask_extent_ratio = 2.0;
  return c;
}

using testing::Sighting;
using testing::sighting;

// Asks about `s` as the base would, and settles the request with `verdict`.
void ask_and_settle(GateLedger& ledger, const Sighting& s, uint32_t id, GateOutcome verdict, int floor = 0) {
  const LedgerDecision d = ledger.rule(floor, s.evidence);
  ASSERT_EQ(d.ruling, GateRuling::Ask);
  ledger.asked(d, id, floor, s.points, s.evidence);
  EXPECT_EQ(ledger.rule(floor, s.evidence).ruling, GateRuling::Wait) << "a verdict is outstanding";
  EXPECT_TRUE(ledger.settle(id, verdict));
}

TEST(GateLedger, AVerdictIsReusedOnTheSameEvidence) {
  GateLedger ledger(ledger_config());
  const Sighting sofa = sighting(5.0, 5.0, {2.0, 5.0});
  EXPECT_EQ(ledger.rule(0, sofa.evidence).why, "new instance");
  ask_and_settle(ledger, sofa, 1, GateOutcome::Accepted);
  // The same sofa a little nearer and a little to the side, its box a little larger: fused, no call.
  const Sighting again = sighting(5.05, 5.02, {2.6, 5.3}, 48);
  EXPECT_EQ(ledger.rule(0, again.evidence).ruling, GateRuling::Fuse);

  const Sighting chair = sighting(1.0, 1.0, {2.0, 5.0});
  EXPECT_EQ(ledger.rule(0, chair.evidence).ruling, GateRuling::Ask) << "another instance is asked about";
  ask_and_settle(ledger, chair, 2, GateOutcome::Rejected);
  EXPECT_EQ(ledger.rule(0, sighting(1.02, 1.0, {2.1, 5.0}).evidence).ruling, GateRuling::Drop);
  EXPECT_EQ(ledger.rule(1, sofa.evidence).ruling, GateRuling::Ask) << "the same place on another floor";
  EXPECT_EQ(ledger.instances(), 2u);
  EXPECT_FALSE(ledger.settle(2, GateOutcome::Accepted)) << "a duplicate verdict changes nothing";
  EXPECT_EQ(ledger.rule(0, chair.evidence).ruling, GateRuling::Drop);
}

TEST(GateLedger, AFailOpenCountsAsAVerdictUntilThereIsNewEvidence) {
  GateLedger ledger(ledger_config());
  const Sighting bed = sighting(4.0, 0.0, {0.0, 0.0});
  ask_and_settle(ledger, bed, 7, GateOutcome::FailOpen);
  EXPECT_EQ(ledger.rule(0, bed.evidence).ruling, GateRuling::Fuse);
}

TEST(GateLedger, ComingCloserByTheMarginAsksAgain) {
  GateLedger ledger(ledger_config());
  ask_and_settle(ledger, sighting(5.0, 0.0, {0.0, 0.0}), 1, GateOutcome::Rejected);
  EXPECT_EQ(ledger.rule(0, sighting(5.0, 0.0, {0.9, 0.0}).evidence).ruling, GateRuling::Drop) << "0.9 m closer";
  const LedgerDecision d = ledger.rule(0, sighting(5.0, 0.0, {1.1, 0.0}).evidence);
  EXPECT_EQ(d.ruling, GateRuling::Ask);
  EXPECT_EQ(d.why, "closer");
  EXPECT_EQ(d.entry, 0) << "the same instance, asked again";
}

TEST(GateLedger, SeeingItFromAnotherSideAsksAgain) {
  GateLedger ledger(ledger_config());
  ask_and_settle(ledger, sighting(0.0, 0.0, {3.0, 0.0}), 1, GateOutcome::Rejected);
  const auto from = [](double degrees) {
    return Eigen::Vector2d(3.0 * std::cos(degrees * M_PI / 180), 3.0 * std::sin(degrees * M_PI / 180));
  };
  EXPECT_EQ(ledger.rule(0, sighting(0.0, 0.0, from(40)).evidence).ruling, GateRuling::Drop);
  const LedgerDecision d = ledger.rule(0, sighting(0.0, 0.0, from(50)).evidence);
  EXPECT_EQ(d.ruling, GateRuling::Ask);
  EXPECT_EQ(d.why, "another side");
}

TEST(GateLedger, AClearlyDifferentBoxAsksAgain) {
  GateLedger ledger(ledger_config());
  ask_and_settle(ledger, sighting(3.0, 0.0, {0.0, 0.0}, 40), 1, GateOutcome::Accepted);
  // From the same place the box grows 1.8x in area (54 px side): the same evidence.
  EXPECT_EQ(ledger.rule(0, sighting(3.0, 0.0, {0.0, 0.0}, 54).evidence).ruling, GateRuling::Fuse);
  const LedgerDecision grown = ledger.rule(0, sighting(3.0, 0.0, {0.0, 0.0}, 57).evidence);  // 2.03x
  EXPECT_EQ(grown.ruling, GateRuling::Ask);
  EXPECT_EQ(grown.why, "different box");
  EXPECT_EQ(ledger.rule(0, sighting(3.0, 0.0, {0.0, 0.0}, 28).evidence).why, "different box") << "half of it hidden";
}

}  // namespace
}  // namespace fsnav::reactive_base
