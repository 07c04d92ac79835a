#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "fsnav/vlm_proxy/budget.hpp"

using namespace fsnav::vlm;
using namespace fsnav::vlm_proxy;

namespace {

BudgetLimits paper_limits() {
  BudgetLimits limits;
  limits.deliberation_calls = 20;
  limits.deliberation_image_calls = 10;
  limits.gate_calls = 5;
  limits.floor_calls = 2;
  limits.decision_limit_s = 180.0;
  return limits;
}

}  // namespace

TEST(Budget, TwentyDeliberationCallsThenRefused) {
  RunLedger ledger(paper_limits());
  for (int i = 0; i < 20; ++i) ASSERT_EQ(ledger.admit("run", PURPOSE_DELIBERATION, false), REFUSAL_NONE) << i;
  EXPECT_EQ(ledger.admit("run", PURPOSE_DELIBERATION, false), REFUSAL_CALL_BUDGET);
  EXPECT_EQ(ledger.admit("run", PURPOSE_DELIBERATION, true), REFUSAL_CALL_BUDGET);
  EXPECT_EQ(ledger.counters("run").calls(), 20u);
  EXPECT_EQ(ledger.admit("other run", PURPOSE_DELIBERATION, false), REFUSAL_NONE);
}

TEST(Budget, TenImageCallsThenOnlyTextCalls) {
  RunLedger ledger(paper_limits());
  for (int i = 0; i < 10; ++i) ASSERT_EQ(ledger.admit("run", PURPOSE_DELIBERATION, true), REFUSAL_NONE) << i;
  EXPECT_EQ(ledger.admit("run", PURPOSE_DELIBERATION, true), REFUSAL_IMAGE_BUDGET);
  // A refused image call is not counted; text calls fill the rest of the 20.
  for (int i = 0; i < 10; ++i) ASSERT_EQ(ledger.admit("run", PURPOSE_DELIBERATION, false), REFUSAL_NONE) << i;
  EXPECT_EQ(ledger.admit("run", PURPOSE_DELIBERATION, false), REFUSAL_CALL_BUDGET);
  const Counters c = ledger.counters("run");
  EXPECT_EQ(c.calls(), 20u);
  EXPECT_EQ(c.image_calls(), 10u);
}

TEST(Budget, GateAndFloorHaveSeparateCapsOutsideTheTwenty) {
  RunLedger ledger(paper_limits());
  for (int i = 0; i < 5; ++i) ASSERT_EQ(ledger.admit("run", PURPOSE_GATE, true), REFUSAL_NONE);
  EXPECT_EQ(ledger.admit("run", PURPOSE_GATE, true), REFUSAL_PURPOSE_CAP);
  for (int i = 0; i < 2; ++i) ASSERT_EQ(ledger.admit("run", PURPOSE_FLOOR, false), REFUSAL_NONE);
  EXPECT_EQ(ledger.admit("run", PURPOSE_FLOOR, false), REFUSAL_PURPOSE_CAP);
  // Neither touched the deliberation budget.
  const Counters c = ledger.counters("run");
  EXPECT_EQ(c.calls(), 0u);
  EXPECT_EQ(c.image_calls(), 0u);
  EXPECT_EQ(c.gate_calls(), 5u);
  EXPECT_EQ(c.floor_calls(), 2u);
  for (int i = 0; i < 10; ++i) ASSERT_EQ(ledger.admit("run", PURPOSE_DELIBERATION, true), REFUSAL_NONE);
  // And spending deliberation does not touch them.
  EXPECT_EQ(ledger.admit("run2", PURPOSE_GATE, false), REFUSAL_NONE);
}

TEST(Budget, UnspecifiedPurposeIsInvalid) {
  RunLedger ledger(paper_limits());
  EXPECT_EQ(ledger.admit("run", PURPOSE_UNSPECIFIED, false), REFUSAL_INVALID_REQUEST);
  EXPECT_EQ(ledger.counters("run").calls(), 0u);
}

TEST(Budget, ConcurrentCallersCannotOvershoot) {
  RunLedger ledger(paper_limits());
  std::atomic<int> admitted{0}, admitted_images{0}, admitted_gate{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < 8; ++t) {
    threads.emplace_back([&, t] {
      for (int i = 0; i < 50; ++i) {
        const bool images = (i + t) % 2 == 0;
        if (ledger.admit("run", PURPOSE_DELIBERATION, images) == REFUSAL_NONE) {
          ++admitted;
          if (images) ++admitted_images;
        }
        if (ledger.admit("run", PURPOSE_GATE, true) == REFUSAL_NONE) ++admitted_gate;
      }
    });
  }
  for (auto& t : threads) t.join();
  EXPECT_EQ(admitted.load(), 20);
  EXPECT_LE(admitted_images.load(), 10);
  EXPECT_EQ(admitted_gate.load(), 5);
  EXPECT_EQ(ledger.counters("run").calls(), 20u);
  EXPECT_EQ(ledger.counters("run").image_calls(), static_cast<uint32_t>(admitted_images.load()));
}

TEST(Watchdog, DecisionOverTheLimitDisablesTheRun) {
  RunLedger ledger(paper_limits());
  ASSERT_EQ(ledger.admit("run", PURPOSE_DELIBERATION, false), REFUSAL_NONE);
  ledger.charge("run", "d1", PURPOSE_DELIBERATION, 100.0);
  EXPECT_DOUBLE_EQ(ledger.decision_time_left("run", "d1"), 80.0);
  EXPECT_FALSE(ledger.counters("run").disabled());
  // Another decision has its own 180 s.
  ledger.charge("run", "d2", PURPOSE_DELIBERATION, 150.0);
  EXPECT_FALSE(ledger.counters("run").disabled());
  ledger.charge("run", "d1", PURPOSE_DELIBERATION, 81.0);
  EXPECT_TRUE(ledger.counters("run").disabled());
  EXPECT_DOUBLE_EQ(ledger.counters("run").think_s(), 331.0);
  // Every purpose is refused from now on, budgets left or not.
  EXPECT_EQ(ledger.admit("run", PURPOSE_DELIBERATION, false), REFUSAL_WATCHDOG);
  EXPECT_EQ(ledger.admit("run", PURPOSE_GATE, false), REFUSAL_WATCHDOG);
  EXPECT_EQ(ledger.admit("run", PURPOSE_FLOOR, false), REFUSAL_WATCHDOG);
  EXPECT_EQ(ledger.admit("next run", PURPOSE_DELIBERATION, false), REFUSAL_NONE);
}

TEST(Watchdog, GateSecondsDoNotCountAsThinkTime) {
  RunLedger ledger(paper_limits());
  ledger.charge("run", "gate-1", PURPOSE_GATE, 3.0);
  EXPECT_DOUBLE_EQ(ledger.counters("run").think_s(), 0.0);
}

TEST(Budget, OldestRunIsForgottenBeyondTheTrackedLimit) {
  BudgetLimits limits = paper_limits();
  limits.max_tracked_runs = 2;
  RunLedger ledger(limits);
  ledger.admit("a", PURPOSE_DELIBERATION, false);
  ledger.admit("b", PURPOSE_DELIBERATION, false);
  ledger.admit("c", PURPOSE_DELIBERATION, false);
  EXPECT_EQ(ledger.counters("a").calls(), 0u);
  EXPECT_EQ(ledger.counters("b").calls(), 1u);
  EXPECT_EQ(ledger.counters("c").calls(), 1u);
}
