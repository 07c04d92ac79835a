// The deliberator's loops against a live vlm_proxy whose sim backend asks sim_bridge's
// oracle about a running episode, with the real memory_store (DDS domains 171-174). The
// test writes the memory and sends the triggers as the reactive base would; the scenario
// is placed with the building's ground truth, and the sim backend (accuracy 1, no faults)
// must answer each typed task from the oracle exactly.
#include <csignal>

#include "fsnav/sim_bridge/episode_sampler.hpp"
#include "fsnav/sim_bridge/navigation.hpp"
#include "fsnav/vlm_client/client.hpp"
#include "slow_stack.hpp"

namespace fsnav::integration {
namespace {

const std::vector<std::string> kGoals{"bed", "toilet", "sofa", "tv_monitor", "plant", "chair"};

// A room type the sim backend's affinity table makes goal-relevant, and one it does not.
std::string relevant_room(const std::string& goal) {
  if (goal == "bed") return "bedroom";
  if (goal == "toilet") return "bathroom";
  if (goal == "chair") return "dining_room";
  return "living_room";
}
const std::string kIrrelevantRoom = "garage";

// A floor-0 episode of a generated one-floor building, and its goal's distance field,
// built in place: the goal field points at the building.
struct Scene {
  Scene(const TempDir& dir, uint64_t seed) : world(make_world(dir.str(), 1, seed)) {
    auto episodes = sim_bridge::sample_episodes(world.building, kGoals, 1, seed);
    if (episodes.empty()) throw std::runtime_error("no episode");
    episode = episodes[0];
    field = sim_bridge::goal_field(world.building, episode.goal_category);
  }
  Scene(const Scene&) = delete;
  Scene& operator=(const Scene&) = delete;
  World world;
  episodes::Episode episode;
  sim_bridge::GoalField field;
};

// Navigable floor-0 points whose geodesic to the goal is in [low, high], each at least
// `spacing_m` from the others and from `taken` (so their room footprints stay apart).
std::vector<Eigen::Vector2d> spaced_points(const Scene& s, double low, double high, size_t count, double spacing_m,
                                           std::vector<Eigen::Vector2d>& taken) {
  std::vector<Eigen::Vector2d> out;
  for (const auto& p : navigable_points(s.world.building.floors[0])) {
    const float d = s.field.distance.at_world(0, p.x(), p.y());
    if (!std::isfinite(d) || d < low || d > high) continue;
    if (std::any_of(taken.begin(), taken.end(), [&](const auto& t) { return (t - p).norm() < spacing_m; })) continue;
    out.push_back(p);
    taken.push_back(p);
    if (out.size() == count) return out;
  }
  throw std::runtime_error("the building has too few points at " + std::to_string(low) + "-" + std::to_string(high) +
                           " m from the goal");
}

void add_frontiers(dds::Sample<fsnav_msg_Trigger>& t, const std::vector<fsnav_msg_FrontierInfo>& frontiers) {
  dds::assign_sequence(t->frontiers, frontiers);
}

// A camera pose 1 m from `p` that sees it: navigable, with a clear line of sight at camera
// height, looking at it (x, y, yaw). The first of eight directions that works.
Eigen::Vector3d view_of(const Scene& s, const Eigen::Vector2d& p) {
  const auto& floor = s.world.building.floors[0];
  for (int k = 0; k < 8; ++k) {
    const double yaw = k * std::numbers::pi / 4;
    const Eigen::Vector2d camera = p - Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
    if (floor.navigable_at(camera.x(), camera.y()) &&
        sim_bridge::line_of_sight(s.world.building, floor, camera.x(), camera.y(), p.x(), p.y(), 0.2))
      return {camera.x(), camera.y(), yaw};
  }
  throw std::runtime_error("no view 1 m from the frontier sees it");
}

vlm::Counters run_counters(const SlowStack& stack, const Driver& driver) {
  vlm_client::VlmClient client(stack.proxy_address());
  auto counters = client.run_counters(driver.run_key(), std::chrono::steady_clock::now() + 5s);
  if (!counters) throw std::runtime_error(counters.error());
  return *counters;
}

TEST(DeliberatorWithSimProxy, DistantFrontierImageRoundThenTextRound) {
  TempDir dir("frontier");
  const Scene s(dir, 4);
  std::vector<Eigen::Vector2d> taken;
  const auto near = spaced_points(s, 0.0, 1.5, 1, 3.0, taken);
  const auto far = spaced_points(s, 6.5, 1e9, 2, 3.0, taken);  // nothing within 6 m

  SlowStack stack(171, dir, {.memory = true, .deliberator = true});
  Driver driver(171);
  const auto& e = s.episode;
  ASSERT_TRUE(driver.start_episode(s.world, "integ-frontier:0", e.goal_category, 0, e.start_x, e.start_y, e.start_yaw))
      << stack.logs();
  ASSERT_TRUE(driver.wait_for_memory() && driver.wait_for_deliberator()) << stack.logs();

  // Image round: nothing is known about either frontier but the view that discovered it
  // (taken 1 m before it, looking at it, with nothing in between: the sim VLM credits a view
  // only with what is in its line of sight), so the text cannot separate them.
  const auto far_view = view_of(s, far[0]), near_view = view_of(s, near[0]);
  driver.write_keyframe(1, 1, 0, far_view.x(), far_view.y(), far_view.z());
  driver.write_keyframe(2, 2, 0, near_view.x(), near_view.y(), near_view.z());
  ASSERT_TRUE(driver.keyframe_stored(1) && driver.keyframe_stored(2)) << stack.log("memory_store");
  auto first = driver.trigger(fsnav_msg_TRIGGER_DISTANT_FRONTIER, 10, 0, e.start_x, e.start_y, e.start_yaw);
  add_frontiers(first, {{1, far[0].x(), far[0].y(), 0.5f, 3.0f, 1}, {2, near[0].x(), near[0].y(), 0.5f, 4.0f, 2}});
  auto chosen = driver.deliberate(first);
  ASSERT_TRUE(chosen) << dds::to_string(chosen.error()) << stack.logs();
  EXPECT_EQ((*chosen)->fallback, fsnav_msg_FALLBACK_NONE) << (*chosen)->rationale << stack.log("deliberator");
  EXPECT_EQ((*chosen)->kind, fsnav_msg_COMMAND_PERSISTENT_TARGET);
  EXPECT_DOUBLE_EQ((*chosen)->target_x, near[0].x()) << "the image round picks the frontier with the goal behind it";
  EXPECT_DOUBLE_EQ((*chosen)->target_y, near[0].y());
  EXPECT_EQ((*chosen)->calls, 2u);        // text round, then the round with both views
  EXPECT_EQ((*chosen)->image_calls, 1u);
  EXPECT_GT((*chosen)->think_s, 0.0);

  // Text round: three frontiers, two in goal-relevant rooms; the oracle says which of
  // those has the goal behind it.
  driver.write_room(s.world.building.floors[0], 20, 0, far[0].x(), far[0].y(), 0.8, kIrrelevantRoom);
  driver.write_room(s.world.building.floors[0], 21, 0, far[1].x(), far[1].y(), 0.8, relevant_room(e.goal_category));
  driver.write_room(s.world.building.floors[0], 22, 0, near[0].x(), near[0].y(), 0.8, relevant_room(e.goal_category));
  ASSERT_TRUE(driver.room_known(0, near[0].x(), near[0].y(), relevant_room(e.goal_category)) &&
              driver.room_known(0, far[0].x(), far[0].y(), kIrrelevantRoom))
      << stack.log("memory_store");
  auto second = driver.trigger(fsnav_msg_TRIGGER_DISTANT_FRONTIER, 40, 0, e.start_x, e.start_y, e.start_yaw);
  add_frontiers(second, {{3, far[0].x(), far[0].y(), 0.5f, 3.0f, 0},
                         {4, far[1].x(), far[1].y(), 0.5f, 4.0f, 0},
                         {5, near[0].x(), near[0].y(), 0.5f, 5.0f, 0}});
  chosen = driver.deliberate(second);
  ASSERT_TRUE(chosen) << dds::to_string(chosen.error());
  EXPECT_EQ((*chosen)->kind, fsnav_msg_COMMAND_PERSISTENT_TARGET) << (*chosen)->rationale;
  EXPECT_DOUBLE_EQ((*chosen)->target_x, near[0].x()) << (*chosen)->rationale;
  EXPECT_DOUBLE_EQ((*chosen)->target_y, near[0].y());
  EXPECT_EQ((*chosen)->calls, 1u);
  EXPECT_EQ((*chosen)->image_calls, 0u);

  const vlm::Counters counters = run_counters(stack, driver);
  EXPECT_EQ(counters.calls(), 3u);
  EXPECT_EQ(counters.image_calls(), 1u);
  EXPECT_EQ(counters.floor_calls(), 0u);
}

TEST(DeliberatorWithSimProxy, EscapeHeadingsAvoidTriedOnesThenTheProxyDies) {
  TempDir dir("escape");
  const Scene s(dir, 6);
  const auto& e = s.episode;
  SlowStack stack(172, dir, {.memory = true, .deliberator = true});
  Driver driver(172);
  ASSERT_TRUE(driver.start_episode(s.world, "integ-escape:0", e.goal_category, 0, e.start_x, e.start_y, e.start_yaw))
      << stack.logs();
  ASSERT_TRUE(driver.wait_for_memory() && driver.wait_for_deliberator()) << stack.logs();

  // Stalled at the start, turned away from +x so that relative and world yaws differ.
  const double yaw = wrap_pi(e.start_yaw + 1.0);
  driver.write_keyframe(1, 1, 0, e.start_x, e.start_y, yaw);
  ASSERT_TRUE(driver.keyframe_stored(1)) << stack.log("memory_store");
  const auto free = driver.ask_oracle(fsnav_msg_ORACLE_FREE_HEADINGS, 0, e.start_x, e.start_y, yaw);
  const auto headings = free["headings_rad"].get<std::vector<double>>();
  const auto clearance = free["clearance_m"].get<std::vector<double>>();
  ASSERT_EQ(headings.size(), clearance.size());
  auto clearance_of = [&](double heading) {
    for (size_t i = 0; i < headings.size(); ++i)
      if (std::abs(wrap_pi(headings[i] - heading)) < 1e-3) return clearance[i];
    ADD_FAILURE() << "heading " << heading << " is not one of the oracle's";
    return -1.0;
  };
  // The best clearance among headings at least 20° from every tried one that the view (the
  // keyframe, looking along `yaw`) shows: inside its 79° field of view (config/vlm_sim.yaml
  // hfov_deg). The sim VLM answers from what the image shows.
  auto best_untried = [&](const std::vector<double>& tried) {
    double best = -1;
    for (size_t i = 0; i < headings.size(); ++i) {
      const bool near_tried = std::any_of(tried.begin(), tried.end(), [&](double t) {
        return std::abs(wrap_pi(headings[i] - t)) < 20.0 * std::numbers::pi / 180.0;
      });
      const bool in_view = std::abs(wrap_pi(headings[i] - yaw)) <= 79.0 * std::numbers::pi / 360.0;
      if (!near_tried && in_view) best = std::max(best, clearance[i]);
    }
    return best;
  };
  const double clearest = headings[std::max_element(clearance.begin(), clearance.end()) - clearance.begin()];

  // Round 1: the base already tried the clearest direction (world frame).
  std::vector<double> tried{clearest};
  for (long step : {10L, 30L}) {
    auto stall = driver.trigger(fsnav_msg_TRIGGER_CONTACT_STALL, step, 0, e.start_x, e.start_y, yaw);
    const float base_tried = static_cast<float>(clearest);
    dds::assign_sequence(stall->tried_headings_rad, &base_tried, 1);
    stall->keyframe_id = 1;
    auto escape = driver.deliberate(stall);
    ASSERT_TRUE(escape) << dds::to_string(escape.error()) << stack.logs();
    ASSERT_EQ((*escape)->kind, fsnav_msg_COMMAND_ESCAPE_MACRO) << (*escape)->rationale << stack.log("deliberator");
    const double heading = (*escape)->heading_rad;
    for (double t : tried) EXPECT_GE(std::abs(wrap_pi(heading - t)), 20.0 * std::numbers::pi / 180.0) << "step " << step;
    if (best_untried(tried) >= 1.0) {
      EXPECT_DOUBLE_EQ(clearance_of(heading), best_untried(tried)) << "step " << step;
    } else {  // nothing open in view: a direction the image cannot show
      EXPECT_GT(std::abs(wrap_pi(heading - yaw)), 79.0 * std::numbers::pi / 360.0) << "step " << step;
    }
    // The macro turns from the robot's yaw to the world heading, 30° a turn, CCW = left.
    const double relative = wrap_pi(heading - yaw);
    const long turns = std::lround(std::abs(relative) / (std::numbers::pi / 6));
    ASSERT_EQ((*escape)->macro._length, static_cast<uint32_t>(turns + 4));
    const bool about_turn = std::abs(relative) > std::numbers::pi - 0.01;  // either way round is right
    for (long i = 0; i < turns && !about_turn; ++i)
      EXPECT_EQ((*escape)->macro._buffer[i], relative > 0 ? fsnav_msg_ACTION_TURN_LEFT : fsnav_msg_ACTION_TURN_RIGHT);
    EXPECT_EQ((*escape)->macro._buffer[turns], fsnav_msg_ACTION_MOVE_FORWARD);
    EXPECT_EQ((*escape)->calls, 1u);
    EXPECT_EQ((*escape)->image_calls, 1u);
    tried.push_back(heading);  // round 2 is the same stall: the deliberator adds its own try
  }
  EXPECT_EQ(run_counters(stack, driver).calls(), 2u);

  // The proxy dies: a new stall elsewhere falls back to the base, and nothing was spent.
  stack.kill_proxy();
  auto stall = driver.trigger(fsnav_msg_TRIGGER_CONTACT_STALL, 200, 0, e.start_x + 3, e.start_y, yaw);
  stall->keyframe_id = 1;
  auto fallback = driver.deliberate(stall);
  ASSERT_TRUE(fallback) << dds::to_string(fallback.error()) << stack.log("deliberator");
  EXPECT_EQ((*fallback)->kind, fsnav_msg_COMMAND_NONE);
  EXPECT_EQ((*fallback)->fallback, fsnav_msg_FALLBACK_OUTAGE) << (*fallback)->rationale;
  EXPECT_EQ((*fallback)->calls, 0u) << "the proxy never saw the call";
  EXPECT_EQ((*fallback)->image_calls, 0u);
}

// A pose from which the oracle's view shows nothing at all: every ray of the fan leaves
// the navigable mask within 0.15 m (facing into a corner).
std::vector<std::pair<Eigen::Vector2d, double>> boxed_in_views(const building::Floor& f) {
  std::vector<std::pair<Eigen::Vector2d, double>> out;
  for (const auto& p : navigable_points(f, 2)) {
    for (int k = 0; k < 24; ++k) {
      const double yaw = wrap_pi(k * std::numbers::pi / 12);
      bool blocked = true;
      for (int ray = -4; ray <= 4 && blocked; ++ray) {
        const double h = yaw + ray * kHfovRad / 8;
        for (double d : {0.1, 0.15}) blocked = blocked && !f.navigable_at(p.x() + d * std::cos(h), p.y() + d * std::sin(h));
      }
      if (blocked) out.push_back({p, yaw});
    }
  }
  return out;
}

TEST(DeliberatorWithSimProxy, RescanMontageChecksEveryTile) {
  TempDir dir("rescan");
  const Scene s(dir, 8);
  const auto& e = s.episode;
  const building::Floor& floor = s.world.building.floors[0];
  SlowStack stack(173, dir, {.memory = true, .deliberator = true});
  Driver driver(173);
  ASSERT_TRUE(driver.start_episode(s.world, "integ-rescan:0", e.goal_category, 0, e.start_x, e.start_y, e.start_yaw))
      << stack.logs();
  ASSERT_TRUE(driver.wait_for_memory() && driver.wait_for_deliberator()) << stack.logs();

  // Tiles 1 and 2 show no passage, tile 3 does: as the oracle itself says.
  std::vector<std::pair<Eigen::Vector2d, double>> blind;
  for (const auto& [p, yaw] : boxed_in_views(floor)) {
    if (blind.size() == 2) break;
    if (!driver.ask_oracle(fsnav_msg_ORACLE_KEYFRAME_PASSAGE, 0, p.x(), p.y(), yaw)["shows_passage"].get<bool>())
      blind.push_back({p, yaw});
  }
  ASSERT_EQ(blind.size(), 2u) << "no corner views in this building";
  std::optional<std::pair<Eigen::Vector2d, double>> open;
  std::vector<Eigen::Vector2d> taken{{e.start_x, e.start_y}};
  for (const auto& p : spaced_points(s, 0.0, 1e9, 6, 4.0, taken)) {
    if (open) break;
    for (int k = 0; k < 4 && !open; ++k) {
      const double yaw = k * std::numbers::pi / 2;
      if (driver.ask_oracle(fsnav_msg_ORACLE_KEYFRAME_PASSAGE, 0, p.x(), p.y(), yaw)["shows_passage"].get<bool>())
        open = {{p, yaw}};
    }
  }
  ASSERT_TRUE(open) << "no view with a passage";
  driver.write_keyframe(1, 1, 0, blind[0].first.x(), blind[0].first.y(), blind[0].second);
  driver.write_keyframe(2, 2, 0, blind[1].first.x(), blind[1].first.y(), blind[1].second);
  driver.write_keyframe(3, 3, 0, open->first.x(), open->first.y(), open->second);
  ASSERT_TRUE(driver.keyframe_stored(1) && driver.keyframe_stored(2) && driver.keyframe_stored(3));

  auto exhausted = driver.trigger(fsnav_msg_TRIGGER_FRONTIER_EXHAUSTION, 30, 0, e.start_x, e.start_y, e.start_yaw);
  auto found = driver.deliberate(exhausted);
  ASSERT_TRUE(found) << dds::to_string(found.error()) << stack.logs();
  ASSERT_EQ((*found)->kind, fsnav_msg_COMMAND_PERSISTENT_TARGET) << (*found)->rationale << stack.log("deliberator");
  EXPECT_DOUBLE_EQ((*found)->target_x, open->first.x()) << (*found)->rationale;
  EXPECT_DOUBLE_EQ((*found)->target_y, open->first.y());
  EXPECT_EQ(std::string((*found)->rationale).rfind("view 3", 0), 0u) << (*found)->rationale;
  EXPECT_EQ((*found)->calls, 1u);
  EXPECT_EQ((*found)->image_calls, 1u);  // one montage image, within the per-call cap
  const vlm::Counters counters = run_counters(stack, driver);
  EXPECT_EQ(counters.calls(), 1u) << counters.DebugString() << stack.log("vlm_proxy") << stack.log("deliberator");
  EXPECT_EQ(counters.image_calls(), 1u);
}

// A two-floor building whose goal category has view points on floor 1 only, and a start
// on floor 0 that can reach it.
struct FloorScene {
  World world;
  std::string goal;
  Eigen::Vector2d start;
};

FloorScene make_floor_scene(const TempDir& dir) {
  for (uint64_t seed = 1; seed <= 40; ++seed) {
    sim_bridge::GeneratorParams g;
    g.name = "integ";
    g.seed = seed;
    g.floors = 2;
    g.width_m = 14;
    g.depth_m = 10;
    const building::Building b = sim_bridge::generate_building(g);
    for (const auto& goal : kGoals) {
      const sim_bridge::GoalField field = sim_bridge::goal_field(b, goal);
      if (field.instances_with_view_points.empty()) continue;
      const bool upstairs_only = std::all_of(field.instances_with_view_points.begin(), field.instances_with_view_points.end(),
                                             [&](size_t i) { return b.objects[i].floor == 1; });
      if (!upstairs_only) continue;
      for (const auto& p : navigable_points(b.floors[0]))
        if (std::isfinite(field.distance.at_world(0, p.x(), p.y()))) {
          World world = make_world(dir.str(), 2, seed);
          return {std::move(world), goal, p};
        }
    }
  }
  throw std::runtime_error("no generated building has a goal upstairs only");
}

TEST(DeliberatorWithSimProxy, FloorChangeOnTheFloorCap) {
  TempDir dir("floor");
  const FloorScene s = make_floor_scene(dir);
  SlowStack stack(174, dir, {.memory = true, .deliberator = true});
  Driver driver(174);
  ASSERT_TRUE(driver.start_episode(s.world, "integ-floor:0", s.goal, 0, s.start.x(), s.start.y(), 0.0)) << stack.logs();
  ASSERT_TRUE(driver.wait_for_memory() && driver.wait_for_deliberator()) << stack.logs();

  auto stalled = driver.trigger(fsnav_msg_TRIGGER_FLOOR_STALL, 50, 0, s.start.x(), s.start.y(), 0.0);
  const std::vector<fsnav_msg_FloorInfo> floors{{0, 40.0f, 0, true, false}, {1, 0.0f, 0, false, true}};
  dds::assign_sequence(stalled->floors, floors);
  auto command = driver.deliberate(stalled);
  ASSERT_TRUE(command) << dds::to_string(command.error()) << stack.logs();
  EXPECT_EQ((*command)->kind, fsnav_msg_COMMAND_CHANGE_FLOOR) << (*command)->rationale << stack.log("deliberator");
  EXPECT_EQ((*command)->target_floor, 1);
  EXPECT_EQ((*command)->calls, 1u);
  EXPECT_EQ((*command)->image_calls, 0u);

  // Counted on the floor cap, not the deliberation budget.
  const vlm::Counters counters = run_counters(stack, driver);
  EXPECT_EQ(counters.floor_calls(), 1u);
  EXPECT_EQ(counters.calls(), 0u);
}

}  // namespace
}  // namespace fsnav::integration
