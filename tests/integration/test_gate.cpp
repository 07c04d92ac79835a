// The verification gate against a live vlm_proxy whose sim backend asks sim_bridge's oracle
// about a running episode (DDS domain 170): a true and a false detection get ACCEPT and
// REJECT, the calls land on the proxy's budget of the run key the deliberator uses too,
// and a killed proxy makes the gate fail open.
#include <csignal>

#include "fsnav/sim_bridge/episode_sampler.hpp"
#include "fsnav/vlm_client/client.hpp"
#include "slow_stack.hpp"

namespace fsnav::integration {
namespace {

constexpr int kDomain = 170;

// A navigable point at least `clear_m` from every instance of `category` on the floor.
Eigen::Vector2d away_from(const building::Building& b, const std::string& category, double clear_m) {
  for (const auto& p : navigable_points(b.floors[0])) {
    bool clear = true;
    for (size_t i : b.instances_of(category)) {
      if (b.objects[i].floor == 0 && b.objects[i].distance_to(p.x(), p.y()) < clear_m) clear = false;
    }
    if (clear) return p;
  }
  throw std::runtime_error("no point away from every " + category);
}

TEST(GateWithSimProxy, VerdictsFromTheOracleAndFailOpenWithoutTheProxy) {
  TempDir dir("gate");
  const World world = make_world(dir.str(), 1, 3);
  const auto episodes = sim_bridge::sample_episodes(world.building, {"bed", "toilet", "sofa", "tv_monitor", "plant", "chair"}, 1, 5);
  ASSERT_EQ(episodes.size(), 1u);
  const episodes::Episode& e = episodes[0];
  const sim_bridge::GoalField field = sim_bridge::goal_field(world.building, e.goal_category);
  ASSERT_FALSE(field.instances_with_view_points.empty());
  const building::ObjectBox& goal = world.building.objects[field.instances_with_view_points[0]];
  const Eigen::Vector2d elsewhere = away_from(world.building, e.goal_category, 2.0);
  const std::string other_category = e.goal_category == "toilet" ? "bed" : "toilet";

  SlowStack stack(kDomain, dir, {.gate = true});
  Driver driver(kDomain);
  ASSERT_TRUE(driver.start_episode(world, "integ-gate:0", e.goal_category, e.floor, e.start_x, e.start_y, e.start_yaw))
      << stack.logs();
  ASSERT_TRUE(driver.wait_for_gate()) << stack.logs();

  auto at_goal = driver.verify(1, 5, e.goal_category, goal.floor, goal.centre_x(), goal.centre_y());
  ASSERT_TRUE(at_goal) << dds::to_string(at_goal.error()) << stack.logs();
  EXPECT_EQ((*at_goal)->verdict, fsnav_msg_GATE_ACCEPT) << (*at_goal)->reason;
  EXPECT_EQ((*at_goal)->candidate_id, 1u);

  auto nothing_there = driver.verify(2, 6, e.goal_category, 0, elsewhere.x(), elsewhere.y());
  ASSERT_TRUE(nothing_there) << dds::to_string(nothing_there.error());
  EXPECT_EQ((*nothing_there)->verdict, fsnav_msg_GATE_REJECT) << (*nothing_there)->reason;

  // The right place but the wrong class: the oracle is asked about the proposed category.
  auto wrong_class = driver.verify(3, 7, other_category, goal.floor, goal.centre_x(), goal.centre_y());
  ASSERT_TRUE(wrong_class) << dds::to_string(wrong_class.error());
  EXPECT_EQ((*wrong_class)->verdict, fsnav_msg_GATE_REJECT) << (*wrong_class)->reason;

  // The gate spends the budget of <run>/<arm>/<episode>, the deliberator's key.
  vlm_client::VlmClient client(stack.proxy_address());
  auto counters = client.run_counters(driver.run_key(), std::chrono::steady_clock::now() + 5s);
  ASSERT_TRUE(counters) << counters.error();
  EXPECT_EQ(counters->gate_calls(), 3u);
  EXPECT_EQ(counters->calls(), 0u);

  stack.kill_proxy();
  auto no_proxy = driver.verify(4, 8, e.goal_category, 0, elsewhere.x(), elsewhere.y());
  ASSERT_TRUE(no_proxy) << dds::to_string(no_proxy.error()) << stack.log("verification_gate");
  EXPECT_EQ((*no_proxy)->verdict, fsnav_msg_GATE_ACCEPT_FAIL_OPEN) << (*no_proxy)->reason;
  EXPECT_NE(std::string((*no_proxy)->reason).find("outage"), std::string::npos) << (*no_proxy)->reason;
}

}  // namespace
}  // namespace fsnav::integration
