// The reactive base's episode counters add up the deliberator's commands the way the
// proxy counts calls: a floor-stall answer goes to floor_calls (the floor decision's own
// cap), every other loop's to calls / image_calls; think time is summed for all.
#include <gtest/gtest.h>

#include "fsnav/common/config.hpp"
#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/reactive_base.hpp"

namespace fsnav::integration {
namespace {

using namespace fsnav::reactive_base;

ReactiveBase make_base() {
  const ReactiveConfig config =
      load_reactive_config(Config::load(std::string(FSNAV_SOURCE_DIR) + "/config/reactive_base.yaml"));
  EpisodeContext episode;
  episode.episode_id = "integ-counters:0";
  episode.goal_category = "bed";
  return ReactiveBase(config, episode);
}

DeliberatorCommand answered(uint64_t calls, uint64_t image_calls, double think_s, FallbackCause fallback) {
  DeliberatorCommand c;
  c.kind = CommandKind::None;
  c.fallback = fallback;
  c.calls = calls;
  c.image_calls = image_calls;
  c.think_s = think_s;
  return c;
}

TEST(BaseCounters, FloorStallCallsAreCountedApartFromDeliberation) {
  ReactiveBase base = make_base();
  // The floor loop's single text call, declined ("stay on this floor"): still a floor call.
  base.apply_command(TriggerKind::FloorStall, answered(1, 0, 2.6, FallbackCause::Declined));
  EXPECT_EQ(base.counters().floor_calls, 1u);
  EXPECT_EQ(base.counters().calls, 0u);
  EXPECT_EQ(base.counters().image_calls, 0u);

  // A distant-frontier decision with a text round and an image round.
  base.apply_command(TriggerKind::DistantFrontier, answered(2, 1, 5.7, FallbackCause::Unparsable));
  base.apply_command(TriggerKind::FloorStall, answered(1, 0, 2.4, FallbackCause::Declined));
  EXPECT_EQ(base.counters().floor_calls, 2u);
  EXPECT_EQ(base.counters().calls, 2u);
  EXPECT_EQ(base.counters().image_calls, 1u);
  EXPECT_DOUBLE_EQ(base.counters().think_s, 2.6 + 5.7 + 2.4);
  EXPECT_EQ(base.counters().fallbacks, 3u);

  // A floor stall that made no call (memory empty, budget spent) counts nothing.
  base.apply_command(TriggerKind::FloorStall, answered(0, 0, 0.0, FallbackCause::Budget));
  EXPECT_EQ(base.counters().floor_calls, 2u);
}

TEST(BaseCounters, FallbacksAreCountedByCauseAndSumToTheTotal) {
  ReactiveBase base = make_base();
  base.apply_command(TriggerKind::DistantFrontier, answered(1, 0, 2.0, FallbackCause::Budget));
  base.apply_command(TriggerKind::DistantFrontier, answered(2, 1, 4.0, FallbackCause::Unparsable));
  // A command that commands nothing and names no cause: the loop declined.
  base.apply_command(TriggerKind::FrontierExhaustion, answered(1, 1, 3.0, FallbackCause::None));
  // The base's own view of the wait: the deliberator vanished, or nobody runs one.
  base.note_fallback(FallbackCause::DeliberatorLost);
  base.note_fallback(FallbackCause::NoDeliberator);
  base.note_fallback(FallbackCause::NoDeliberator);

  const SlowLayerCounters& c = base.counters();
  EXPECT_EQ(c.fallbacks, 6u);
  const auto at = [&](FallbackCause cause) { return c.fallback_causes[static_cast<size_t>(cause)]; };
  EXPECT_EQ(at(FallbackCause::Budget), 1u);
  EXPECT_EQ(at(FallbackCause::Unparsable), 1u);
  EXPECT_EQ(at(FallbackCause::Declined), 1u);
  EXPECT_EQ(at(FallbackCause::DeliberatorLost), 1u);
  EXPECT_EQ(at(FallbackCause::NoDeliberator), 2u);
  EXPECT_EQ(at(FallbackCause::None), 0u);
  uint64_t sum = 0;
  for (uint64_t n : c.fallback_causes) sum += n;
  EXPECT_EQ(sum, c.fallbacks);
  // The calls of a loop that fell back are still the proxy's calls.
  EXPECT_EQ(c.calls, 4u);
  EXPECT_EQ(c.image_calls, 2u);
}

TEST(BaseCounters, ACommandThatPersistsATargetIsNoFallback) {
  ReactiveBase base = make_base();
  DeliberatorCommand target = answered(1, 0, 2.0, FallbackCause::None);
  target.kind = CommandKind::PersistentTarget;
  target.target_x = 1.0;
  target.validity_steps = 40;
  base.apply_command(TriggerKind::DistantFrontier, target);
  EXPECT_EQ(base.counters().fallbacks, 0u);
  EXPECT_EQ(base.counters().calls, 1u);
}

}  // namespace
}  // namespace fsnav::integration
