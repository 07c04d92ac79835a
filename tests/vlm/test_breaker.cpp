#include <gtest/gtest.h>

#include "fsnav/vlm_proxy/circuit_breaker.hpp"

using namespace fsnav::vlm_proxy;

namespace {
struct BreakerTest : ::testing::Test {
  fsnav::ManualClock clock;
  CircuitBreaker breaker{{3, 30.0}, clock};

  void fail_times(int n) {
    for (int i = 0; i < n; ++i) {
      ASSERT_TRUE(breaker.try_acquire());
      breaker.on_failure();
    }
  }
};
}  // namespace

TEST_F(BreakerTest, OpensAfterThresholdConsecutiveFailures) {
  fail_times(2);
  EXPECT_EQ(breaker.state(), BreakerState::Closed);
  fail_times(1);
  EXPECT_EQ(breaker.state(), BreakerState::Open);
  EXPECT_FALSE(breaker.try_acquire());
}

TEST_F(BreakerTest, SuccessResetsTheCount) {
  fail_times(2);
  ASSERT_TRUE(breaker.try_acquire());
  breaker.on_success();
  fail_times(2);
  EXPECT_EQ(breaker.state(), BreakerState::Closed);
}

TEST_F(BreakerTest, OneHalfOpenProbeAfterCooldownThenClosesOnSuccess) {
  fail_times(3);
  clock.advance(29.9);
  EXPECT_FALSE(breaker.try_acquire());
  clock.advance(0.1);
  EXPECT_TRUE(breaker.try_acquire());
  EXPECT_EQ(breaker.state(), BreakerState::HalfOpen);
  EXPECT_FALSE(breaker.try_acquire()) << "only one probe at a time";
  breaker.on_success();
  EXPECT_EQ(breaker.state(), BreakerState::Closed);
  EXPECT_TRUE(breaker.try_acquire());
}

TEST_F(BreakerTest, FailedProbeReopensForAnotherCooldown) {
  fail_times(3);
  clock.advance(30.0);
  ASSERT_TRUE(breaker.try_acquire());
  breaker.on_failure();
  EXPECT_EQ(breaker.state(), BreakerState::Open);
  clock.advance(29.0);
  EXPECT_FALSE(breaker.try_acquire());
  clock.advance(1.0);
  EXPECT_TRUE(breaker.try_acquire());
}

TEST_F(BreakerTest, AbandonedProbeIsHandedToTheNextCaller) {
  fail_times(3);
  clock.advance(30.0);
  ASSERT_TRUE(breaker.try_acquire());
  breaker.on_abandon();
  EXPECT_EQ(breaker.state(), BreakerState::Open);
  EXPECT_TRUE(breaker.try_acquire()) << "the cool-down has passed already";
}
