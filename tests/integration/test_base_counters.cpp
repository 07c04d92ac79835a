// The reactive base's episode counters add up the deliberator's commands the way the
// proxy counts calls: a floor-stall answer goes to floor_calls (the floor decision's own
// cap), every other loop's to calls / image_calls; think time is summed for all.
#include <gtest/gtest.h>

#include "fsnav/common/config.hpp"
#include "fsnav/reactive/config.hpp"
#include "fsnav/reactive/reactive_base.hpp"

namespace fsnav::integration {
namespace {

using namespace fsnav::reactive;

ReactiveBase make_base() {
  const ReactiveConfig config =
      load_reactive_config(Config::load(std::string(FSNAV_SOURCE_DIR) + "/config/reactive_base.yaml"));
  EpisodeContext episode;
  episode.episode_id = "integ-counters:0";
  episode.goal_category = "bed";
  return ReactiveBase(config, episode);
}

DeliberatorCommand answered(uint64_t calls, uint64_t image_calls, double think_s, bool fallback) {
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
  base.apply_command(TriggerKind::FloorStall, answered(1, 0, 2.6, true));
  EXPECT_EQ(base.counters().floor_calls, 1u);
  EXPECT_EQ(base.counters().calls, 0u);
  EXPECT_EQ(base.counters().image_calls, 0u);

  // A distant-frontier decision with a text round and an image round.
  base.apply_command(TriggerKind::DistantFrontier, answered(2, 1, 5.7, true));
  base.apply_command(TriggerKind::FloorStall, answered(1, 0, 2.4, true));
  EXPECT_EQ(base.counters().floor_calls, 2u);
  EXPECT_EQ(base.counters().calls, 2u);
  EXPECT_EQ(base.counters().image_calls, 1u);
  EXPECT_DOUBLE_EQ(base.counters().think_s, 2.6 + 5.7 + 2.4);
  EXPECT_EQ(base.counters().fallbacks, 3u);

  // A floor stall that made no call (memory empty, budget spent) counts nothing.
  base.apply_command(TriggerKind::FloorStall, answered(0, 0, 0.0, true));
  EXPECT_EQ(base.counters().floor_calls, 2u);
}

}  // namespace
}  // namespace fsnav::integration
