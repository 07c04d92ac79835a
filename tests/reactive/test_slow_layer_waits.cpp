// How long the base waits for the slow layer in a step, by the sim's mode, and what a
// deliberator that gave no command counts as.
#include <gtest/gtest.h>

#include "fsnav/reactive_base/slow_layer_waits.hpp"

namespace fsnav::reactive_base {
namespace {

ServiceConfig waits() {
  ServiceConfig c;
  c.gate_timeout_ms = 500;
  c.gate_timeout_fast_ms = 3000;
  c.command_timeout_ms = 5000;
  c.command_timeout_fast_ms = 20000;
  return c;
}

TEST(SlowLayerWaits, TheSimsModeChoosesTheWait) {
  EXPECT_EQ(gate_wait(waits(), false), std::chrono::milliseconds(500));
  EXPECT_EQ(gate_wait(waits(), true), std::chrono::milliseconds(3000));
  EXPECT_EQ(command_wait(waits(), false), std::chrono::milliseconds(5000));
  EXPECT_EQ(command_wait(waits(), true), std::chrono::milliseconds(20000));
}

TEST(SlowLayerWaits, EachUnansweredRequestHasItsFallbackCause) {
  EXPECT_EQ(fallback_cause(dds::RequestError::Timeout), FallbackCause::Timeout);
  EXPECT_EQ(fallback_cause(dds::RequestError::NoReplier), FallbackCause::NoDeliberator);
  EXPECT_EQ(fallback_cause(dds::RequestError::ReplierLost), FallbackCause::DeliberatorLost);
}

}  // namespace
}  // namespace fsnav::reactive_base
