#include <gtest/gtest.h>

#include "fsnav/reactive_base/arbiter.hpp"
#include "fsnav/reactive_base/triggers.hpp"

namespace fsnav::reactive_base {
namespace {

TriggerConfig config() {
  TriggerConfig c;
  c.contact_window = 6;
  c.contact_threshold = 3;
  c.contact_cooldown = 15;
  c.displacement_window = 10;
  c.displacement_min_m = 0.3;
  return c;
}

// Steps at which the cumulative collision count goes up by one.
std::vector<long> fire_steps(ContactStallDetector& d, const std::vector<long>& bumps, long steps,
                             long suspended_from = -1, long suspended_to = -1) {
  std::vector<long> fired;
  uint64_t collisions = 0;
  for (long t = 0; t < steps; ++t) {
    if (std::find(bumps.begin(), bumps.end(), t) != bumps.end()) ++collisions;
    const bool suspended = t >= suspended_from && t <= suspended_to;
    if (d.update(t, collisions, suspended)) fired.push_back(t);
  }
  return fired;
}

TEST(ContactStall, FiresOncePerStallThenLatches) {
  ContactStallDetector d(config());
  // One long stall: a collision every step from 1 to 12 fires once, at the third.
  EXPECT_EQ(fire_steps(d, {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12}, 20), (std::vector<long>{3}));
}

TEST(ContactStall, CooldownSuppressesASecondStallTooSoon) {
  ContactStallDetector d(config());
  // Stall at 1–3 fires at 3; stall at 12–14 is within the cooldown; stall at 30–32 fires.
  EXPECT_EQ(fire_steps(d, {1, 2, 3, 12, 13, 14, 30, 31, 32}, 40), (std::vector<long>{3, 32}));
}

TEST(ContactStall, SparseContactsBelowThresholdNeverFire) {
  ContactStallDetector d(config());
  EXPECT_TRUE(fire_steps(d, {1, 5, 9, 13, 17}, 30).empty());
}

TEST(ContactStall, SuspendedWhileDeliberating) {
  ContactStallDetector d(config());
  EXPECT_TRUE(fire_steps(d, {2, 3, 4, 5}, 10, 0, 9).empty());
  // The window restarts after the suspension: the first bumps after it count afresh.
  ContactStallDetector e(config());
  EXPECT_EQ(fire_steps(e, {4, 5, 7, 8, 9}, 12, 0, 5), (std::vector<long>{9}));
}

TEST(NoDisplacement, FiresOnceWhenForwardMovesGoNowhere) {
  DisplacementDetector d(config());
  std::vector<long> fired;
  double x = 1.0;
  for (long t = 0; t < 60; ++t) {
    if (t >= 20 && t < 30) x += 0.25;  // it gets free, then is stuck again
    if (d.update(t, Eigen::Vector2d(x, 1.0), true, false)) fired.push_back(t);
  }
  // One event per stall: the latch holds while stuck and is released only by moving away.
  // The second window (28..37) starts 0.25 m from where the robot is stuck again: < 0.3 m.
  EXPECT_EQ(fired, (std::vector<long>{9, 37}));
}

TEST(NoDisplacement, TurningInPlaceAndRealMotionDoNotFire) {
  DisplacementDetector turning(config());
  DisplacementDetector moving(config());
  for (long t = 0; t < 30; ++t) {
    EXPECT_FALSE(turning.update(t, Eigen::Vector2d(0, 0), false, false));
    EXPECT_FALSE(moving.update(t, Eigen::Vector2d(0.25 * t, 0), true, false));
  }
}

TEST(RetriggerGate, FifteenStepsBetweenEventsOfOneLoop) {
  RetriggerGate gate(15);
  EXPECT_TRUE(gate.allowed(TriggerKind::DistantFrontier, 3));
  gate.record(TriggerKind::DistantFrontier, 3);
  EXPECT_FALSE(gate.allowed(TriggerKind::DistantFrontier, 17));
  EXPECT_TRUE(gate.allowed(TriggerKind::DistantFrontier, 18));
  EXPECT_TRUE(gate.allowed(TriggerKind::ContactStall, 4));  // other loops are independent
  EXPECT_EQ(gate.count(TriggerKind::DistantFrontier), 1u);
  EXPECT_EQ(gate.total(), 1u);
  EXPECT_TRUE(distant_frontier(3.5, 3.0));
  EXPECT_FALSE(distant_frontier(2.5, 3.0));
}

TEST(Arbiter, PriorityOrder) {
  ArbiterInputs all{true, true, true, true, true, true, true};
  EXPECT_EQ(arbitrate(all), Authority::RecoveryMacro);
  all.macro_pending = false;
  EXPECT_EQ(arbitrate(all), Authority::StairFsm);
  all.stairs_active = false;
  EXPECT_EQ(arbitrate(all), Authority::Goal);
  all.confirmed_goal = false;
  EXPECT_EQ(arbitrate(all), Authority::SecondLook);  // a possible goal near, after a confirmed one
  all.second_look = false;
  EXPECT_EQ(arbitrate(all), Authority::PersistentTarget);  // a persistent target outranks frontiers
  all.persistent_target = false;
  EXPECT_EQ(arbitrate(all), Authority::Scan);
  all.scan_pending = false;
  EXPECT_EQ(arbitrate(all), Authority::Frontier);
  all.frontier_available = false;
  EXPECT_EQ(arbitrate(all), Authority::None);
  ArbiterInputs target_and_frontier;
  target_and_frontier.persistent_target = true;
  target_and_frontier.frontier_available = true;
  EXPECT_EQ(arbitrate(target_and_frontier), Authority::PersistentTarget);
}

}  // namespace
}  // namespace fsnav::reactive_base
