// Floors from the robot's own height (issue 21, part 3): FloorPlanes, and the base making the
// same decisions whatever floor index the simulator hands it.
#include <gtest/gtest.h>

#include <functional>

#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/floor_planes.hpp"
#include "fsnav/reactive_base/floor_stall.hpp"
#include "fsnav/reactive_base/reactive_base.hpp"
#include "fsnav/reactive_base/trigger_manager.hpp"
#include "shipped_config.hpp"
#include "synthetic_world.hpp"

namespace fsnav::reactive_base {
namespace {

TEST(FloorPlanes, AClimbLeavesTheFloorOnlyWhenTheRobotIsLevelOnTheNextOne) {
  FloorPlanes planes(testing::shipped_config().floors);
  EXPECT_EQ(planes.update(Pose3{0, 0, 0, 0}, false), 0);
  // Up a 45° ramp: every forward move rises as far as it travels.
  for (int i = 1; i <= 12; ++i) EXPECT_EQ(planes.update(Pose3{0.25 * i, 0, 0.25 * i, 0}, true), 0) << "step " << i;
  EXPECT_EQ(planes.update(Pose3{3.25, 0, 3.0, 0}, true), 1) << "level at the top: the floor above";
  EXPECT_EQ(planes.update(Pose3{3.25, 0, 3.0, 1.0}, false), 1);
  // Back down: on the ramp it stays upstairs, level at the bottom it is the known floor 0.
  for (int i = 11; i >= 0; --i) EXPECT_EQ(planes.update(Pose3{0.25 * i, 0, 0.25 * i, M_PI}, true), 1);
  EXPECT_EQ(planes.update(Pose3{-0.25, 0, 0.0, M_PI}, true), 0);
  EXPECT_EQ(planes.planes().size(), 2u);
}

TEST(FloorPlanes, LabelsAreStoreysAboveTheOriginAndNeverShared) {
  FloorPlanes planes(testing::shipped_config().floors);
  EXPECT_EQ(planes.update(Pose3{0, 0, 6.0, 0}, false), 2) << "a start 6 m up is the third storey";
  EXPECT_EQ(planes.update(Pose3{0.25, 0, 6.05, 0}, true), 2) << "drift within the gap: the same floor";
  EXPECT_EQ(planes.update(Pose3{0.5, 0, 2.9, 0}, false), 2) << "no level move yet: still upstairs";
  EXPECT_EQ(planes.update(Pose3{0.75, 0, 2.9, 0}, true), 1);
  // Storeys of 1.6 m: each is a floor of its own, though 3.2 m rounds to storey 1 as 1.6 m does.
  FloorPlanes low(testing::shipped_config().floors);
  EXPECT_EQ(low.update(Pose3{0, 0, 0.0, 0}, false), 0);
  EXPECT_EQ(low.update(Pose3{0.25, 0, 1.6, 0}, false), 0);
  EXPECT_EQ(low.update(Pose3{0.5, 0, 1.6, 0}, true), 1);
  EXPECT_EQ(low.update(Pose3{0.75, 0, 3.2, 0}, false), 1);
  EXPECT_EQ(low.update(Pose3{1.0, 0, 3.2, 0}, true), 2) << "storey 1 is taken: the next one up";
}

// Two different floors: `lower` at z 0, `upper` at z 3. The robot explores the lower one, is
// carried up (as a stair would), explores, and is carried back to where it left. `sim_floor`
// is the index the simulator would hand the base at each step.
constexpr long kCarriedUp = 30, kCarriedDown = 65, kSteps = 120;

struct FloorRun {
  std::vector<ActionKind> actions;
  std::vector<int> floors;  // the base's floor, per step
  bool had_floor_one = false;
};

FloorRun run_two_floors(const std::function<int(long step, int true_floor)>& sim_floor) {
  testing::SyntheticWorld lower(8.0), upper(8.0);
  lower.add_box(testing::Box{4.0, 0.0, 4.1, 3.2, 2.5});
  lower.add_box(testing::Box{4.0, 4.2, 4.1, 8.0, 2.5});
  upper.add_box(testing::Box{0.0, 4.0, 3.0, 4.1, 2.5});
  upper.add_box(testing::Box{4.0, 4.0, 8.0, 4.1, 2.5});
  upper.add_box(testing::Box{5.5, 1.0, 6.5, 2.0, 0.8});
  EpisodeContext context;
  context.episode_id = "floors:0";
  context.goal_category = "bed";  // in neither world: the run explores to the end
  ReactiveBase base(testing::shipped_config(), context);
  const CameraModel camera = testing::test_camera();
  const std::vector<uint8_t> rgb = testing::grey_jpeg(160, 120);
  std::vector<uint16_t> depth;
  Pose3 pose{1.5, 5.0, 0, 0}, left_at;
  uint64_t collisions = 0;
  FloorRun run;
  for (long step = 0; step < kSteps; ++step) {
    if (step == kCarriedUp) left_at = pose, pose = Pose3{6.0, 6.0, 3.0, M_PI};
    if (step == kCarriedDown) pose = left_at;
    const bool up = step >= kCarriedUp && step < kCarriedDown;
    const testing::SyntheticWorld& world = up ? upper : lower;
    StepInput in = world.step_input(camera, pose, step, collisions, rgb, depth);
    in.floor = sim_floor(step, up ? 1 : 0);
    const Decision d = base.step(in);
    run.actions.push_back(d.action);
    run.floors.push_back(d.trace.floor);
    if (d.action == ActionKind::Stop) break;
    world.apply(d.action, pose, collisions);
  }
  run.had_floor_one = base.floor(1) != nullptr;
  return run;
}

TEST(ReactiveBase, AWrongFloorIndexChangesNoDecision) {
  const FloorRun right = run_two_floors([](long, int true_floor) { return true_floor; });
  ASSERT_TRUE(right.had_floor_one) << "the base never opened the upper floor";
  ASSERT_GT(right.floors.size(), static_cast<size_t>(kCarriedDown + 10)) << "the run stopped before it was carried back";
  EXPECT_EQ(right.floors[kCarriedDown - 1], 1) << "upstairs, the base is on floor 1";
  EXPECT_EQ(right.floors.back(), 0) << "carried back, the base is on floor 0 again";
  const FloorRun constant = run_two_floors([](long, int) { return 5; });
  EXPECT_EQ(constant.actions, right.actions) << "a constant wrong index changed the decisions";
  EXPECT_EQ(constant.floors, right.floors);
  const FloorRun garbage = run_two_floors([](long step, int) { return static_cast<int>((step * 7919) % 5) - 2; });
  EXPECT_EQ(garbage.actions, right.actions) << "a garbage index changed the decisions";
  EXPECT_EQ(garbage.floors, right.floors);
}

// A floor with frontiers left and area still coming in stalls once a window of steps shows no
// frontier with a cue of the goal; not before a full window on the floor, not while one
// frontier scores at the no-cue level's threshold, and not once every known floor is visited.
// The planner's costly band is the body's radius plus the margin for sideways drift, and a
// floor's map is built with it.
TEST(FloorState, ThePlannersBandIsTheBodyPlusTheInflationMargin) {
  ReactiveConfig config;
  config.map.agent_radius_m = 0.18;
  const GridTransform transform{0, 0, 0.05};
  const Cell wall{100, 100};
  const Cell at_0_25_m{100, 105};
  for (const double margin : {0.0, 0.1}) {
    config.map.inflation_margin_m = margin;
    EXPECT_DOUBLE_EQ(config.map.inflation_radius_m(), 0.18 + margin);
    FloorState floor(0, transform, 200, config);
    floor.occupancy.mark_obstacle(wall);
    EXPECT_TRUE(floor.occupancy.inflated(Cell{100, 103})) << "0.15 m off, margin " << margin;
    EXPECT_EQ(floor.occupancy.inflated(at_0_25_m), margin > 0) << "0.25 m off, margin " << margin;
  }
}

TEST(FloorStall, AFloorStallsByGainOrByValueAfterAFullWindow) {
  TriggerConfig t = testing::shipped_config().triggers;
  t.floor_stall_value_below = 0.18;  // the rule's candidate value (off as shipped)
  auto floor = make_floor(0, 0, 0, testing::shipped_config());
  EXPECT_EQ(floor_stall_cause(*floor, t, true), FloorStallCause::NoFrontier);
  Frontier dull;
  dull.value = t.floor_stall_value_below - 0.01;
  floor->frontiers = {dull, dull};
  for (int k = 0; k + 1 < t.floor_stall_window; ++k) floor->explored_history.push_back(1.0 * k);
  EXPECT_EQ(floor_stall_cause(*floor, t, true), FloorStallCause::None) << "one step short of the window";
  floor->explored_history.push_back(1.0 * t.floor_stall_window);
  EXPECT_EQ(floor_stall_cause(*floor, t, true), FloorStallCause::NoValue) << "80 m² more, but no cue anywhere";
  EXPECT_EQ(floor_stall_cause(*floor, t, false), FloorStallCause::None) << "no floor left to try: the value rule is moot";
  Frontier cue;
  cue.value = t.floor_stall_value_below;
  floor->frontiers.push_back(cue);
  EXPECT_EQ(floor_stall_cause(*floor, t, true), FloorStallCause::None);
  for (double& m2 : floor->explored_history) m2 = 50.0;
  EXPECT_EQ(floor_stall_cause(*floor, t, true), FloorStallCause::NoGain) << "a cue, but nothing gained in the window";
  TriggerConfig off = t;
  off.floor_stall_value_below = 0;
  floor->frontiers = {dull};
  floor->explored_history.back() = 100.0;
  EXPECT_EQ(floor_stall_cause(*floor, off, true), FloorStallCause::None) << "the value rule turned off";
}

// The slow layer's chosen frontier (a persistent target) is pursued without new frontier
// questions, but it does not hold the robot on a floor that has stalled: the floor is judged
// at every step all the same, and the floor stall is raised.
TEST(FloorStall, IsRaisedWhileTheSlowLayersChosenFrontierIsPursued) {
  const ReactiveConfig& config = testing::shipped_config();
  EpisodeContext episode;
  episode.goal_category = "bed";
  RobotState robot;
  robot.pose = Pose3{0, 0, 0, 0};
  robot.have_pose = true;
  SlowLayerCounters counters;
  TargetSuppression suppression;
  FloorMaps maps(config, robot);
  PathFollower path(config.planner, robot);
  StairController stairs(config, robot, maps, path);
  GateLedger ledger(config.gate);
  DecisionMaker decision(config, robot, maps, stairs, path, suppression, ledger);
  MemoryWriter memory(config.memory, episode.goal_category, robot);
  TriggerManager triggers(config, episode, robot, counters, TriggerManager::Parts{maps, stairs, decision, memory});
  maps.update_floor(ActionKind::TurnLeft);
  maps.here().scan_remaining = 0;
  maps.here().passages.push_back(StairLandmark{Eigen::Vector2d(4, 0), true, false, 1, 0.0, std::nullopt});
  // No frontier left on this floor, and a stair to one not visited.
  DeliberatorCommand command;
  command.kind = CommandKind::PersistentTarget;
  command.target_x = 3.0;
  command.validity_steps = 40;
  decision.follow(command);
  ASSERT_TRUE(decision.persistent_valid());
  robot.step = 20;
  triggers.begin_step();
  PerceptionOutput out;
  triggers.detect(StepInput{}, out);
  ASSERT_EQ(out.triggers.size(), 1u) << "the floor stall, and no frontier question";
  EXPECT_EQ(out.triggers[0].kind, TriggerKind::FloorStall);
}

}  // namespace
}  // namespace fsnav::reactive_base
