// One whole episode with every process (DDS domain 175): sim_bridge, reactive_base,
// memory_store, verification_gate, deliberator and vlm_proxy with the sim backend. The
// counters the base reports in the episode result must be the proxy's counters of the
// same run key: every call the slow layer made was counted once, on the right budget.
#include "fsnav/sim_bridge/episode_sampler.hpp"
#include "fsnav/vlm_client/client.hpp"
#include "slow_stack.hpp"

namespace fsnav::integration {
namespace {

constexpr int kDomain = 175;

TEST(EpisodeWithSimProxy, ResultCountersAreTheProxysCountersOfTheRun) {
  TempDir dir("episode");
  const World world = make_world(dir.str(), 2, 2, 24, 16);
  // The hardest of a few sampled episodes: far enough to need the slow layer.
  const auto episodes = sim_bridge::sample_episodes(world.building, {"bed", "toilet", "sofa", "tv_monitor", "plant", "chair"}, 6, 2);
  ASSERT_FALSE(episodes.empty());
  const episodes::Episode& e = *std::max_element(episodes.begin(), episodes.end(),
                                                  [](const auto& a, const auto& b) { return a.geodesic_m < b.geodesic_m; });

  SlowStack stack(kDomain, dir, {.memory = true, .deliberator = true, .gate = true, .base = true});
  Driver driver(kDomain);
  dds::Reader<fsnav_msg_EpisodeResult> results(driver.participant(), topics::kEpisodeResult);
  ASSERT_TRUE(driver.wait_for_memory() && driver.wait_for_deliberator() && driver.wait_for_gate()) << stack.logs();
  ASSERT_TRUE(driver.wait_for_spec_readers(5)) << stack.logs();  // sim, memory, gate, deliberator, base
  ASSERT_TRUE(driver.start_episode(world, "integ-episode:0", e.goal_category, e.floor, e.start_x, e.start_y, e.start_yaw,
                                   300))
      << stack.logs();

  std::optional<dds::Sample<fsnav_msg_EpisodeResult>> result;
  const auto until = std::chrono::steady_clock::now() + 300s;  // ends with the result; generous for a loaded machine
  while (!result && std::chrono::steady_clock::now() < until) {
    results.wait(100ms);
    for (auto& r : results.take_all())
      if (driver.episode_id() == r.data->episode_id) result = std::move(r.data);
  }
  ASSERT_TRUE(result) << "no result within 90 s\n" << stack.logs();
  const fsnav_msg_EpisodeCounters& c = (**result).counters;

  vlm_client::VlmClient client(stack.proxy_address());
  auto proxy = client.run_counters(driver.run_key(), std::chrono::steady_clock::now() + 5s);
  ASSERT_TRUE(proxy) << proxy.error();
  EXPECT_GT(proxy->calls() + proxy->gate_calls() + proxy->floor_calls(), 0u) << "the episode made no model call";
  EXPECT_EQ(c.calls, proxy->calls());
  EXPECT_EQ(c.image_calls, proxy->image_calls());
  EXPECT_EQ(c.floor_calls, proxy->floor_calls());
  EXPECT_EQ(c.gate_calls, proxy->gate_calls());
  EXPECT_GE(c.think_s, proxy->think_s() - 1e-6);  // the base's think time also holds floor calls
  std::printf("steps %d success %d: calls %u (images %u), gate %u (vetoes %u, fail-open %u), floor %u, "
              "triggers %u, fallbacks %u, rescans %u/%u, think %.1f s\n",
              (**result).steps, (**result).success, c.calls, c.image_calls, c.gate_calls, c.gate_vetoes,
              c.gate_fail_open, c.floor_calls, c.triggers, c.fallbacks, c.rescans_yielding, c.rescans_fired, c.think_s);
}

}  // namespace
}  // namespace fsnav::integration
