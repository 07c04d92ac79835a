#include <gtest/gtest.h>

#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/reactive_base.hpp"
#include "fsnav/reactive_base/view_scan.hpp"
#include "synthetic_world.hpp"

namespace fsnav::reactive_base {
namespace {

using testing::Box;
using testing::SyntheticWorld;

ReactiveConfig base_config() {
  return load_reactive_config(Config::load(std::string(FSNAV_SOURCE_DIR) + "/config/reactive_base.yaml"));
}

// Drives a ReactiveBase against a synthetic world, one lock-step at a time.
struct Episode {
  SyntheticWorld& world;
  ReactiveBase base;
  CameraModel camera = testing::test_camera();
  Pose3 pose;
  uint64_t collisions = 0;
  std::vector<uint16_t> depth;
  std::vector<uint8_t> rgb = testing::grey_jpeg(160, 120);
  long step = 0;

  Episode(SyntheticWorld& w, const Pose3& start, const ReactiveConfig& config, EpisodeContext context)
      : world(w), base(config, std::move(context)), pose(start) {}

  StepInput input() { return world.step_input(camera, pose, step, collisions, rgb, depth); }
  void apply(const Decision& d) {
    world.apply(d.action, pose, collisions);
    ++step;
  }
};

EpisodeContext chair_episode() {
  EpisodeContext c;
  c.episode_id = "test:0";
  c.goal_category = "chair";
  return c;
}

// Two rooms joined by a door; the chair is in the room the robot does not start in.
SyntheticWorld two_rooms() {
  SyntheticWorld world(8.0);
  world.add_box(Box{4.0, 0.0, 4.1, 3.2, 2.5});
  world.add_box(Box{4.0, 4.2, 4.1, 8.0, 2.5});
  world.set_goal("chair", Box{6.4, 1.0, 6.9, 1.5, 0.8});
  return world;
}

TEST(ReactiveBase, ClosedLoopFindsTheGoalInTheOtherRoom) {
  SyntheticWorld world = two_rooms();
  Episode e(world, Pose3{1.5, 5.0, 0, 0}, base_config(), chair_episode());
  Decision d;
  for (; e.step < 400; ) {
    d = e.base.step(e.input());
    if (d.action == ActionKind::Stop) break;
    e.apply(d);
  }
  ASSERT_EQ(d.action, ActionKind::Stop) << "no STOP in 400 steps; at " << e.pose.x << "," << e.pose.y;
  EXPECT_EQ(d.stop_reason, StopReason::GoalReached);
  EXPECT_TRUE(world.goal_within(e.pose, 1.0)) << "stopped at " << e.pose.x << "," << e.pose.y;
  EXPECT_EQ(d.trace.mode, ControlMode::Stopped);
  EXPECT_GT(e.base.ungated_fusions(), 0u);
}

// A stool in the start room looks like a chair to the detector in one of every `period` frames
// that show it; the real chair is in the other room. Returns the base's last decision.
Decision run_with_look_alike(int period, Pose3& pose) {
  SyntheticWorld world = two_rooms();
  // Beside the way to the door, so that it stays in view while the robot leaves the room (in
  // the room's far corner a robot that walks straight to the door saw it in too few frames).
  const Box stool{3.2, 4.9, 3.6, 5.3, 0.5};
  world.add_box(stool);
  SyntheticWorld stool_only(8.0);  // what the detector boxes when it takes the stool for a chair
  stool_only.set_goal("chair", stool);
  Episode e(world, pose, base_config(), chair_episode());
  Decision d;
  int stool_views = 0;
  for (; e.step < 400;) {
    StepInput in = e.input();
    if (auto seen = stool_only.detect_goal(e.camera, e.pose, stool_only.render_depth(e.camera, e.pose))) {
      if (stool_views++ % period == 0) in.detections.push_back(*seen);
    }
    d = e.base.step(in);
    if (d.action == ActionKind::Stop) break;
    e.apply(d);
  }
  pose = e.pose;
  EXPECT_GT(stool_views, 2 * period) << "the stool was in view too rarely for the test to mean anything";
  return d;
}

TEST(ReactiveBase, ALookAlikeDetectedInFewOfItsViewsIsNotTheGoal) {
  Pose3 pose{1.5, 5.0, 0, 0};
  const Decision d = run_with_look_alike(6, pose);
  ASSERT_EQ(d.action, ActionKind::Stop) << "no STOP in 400 steps; at " << pose.x << "," << pose.y;
  EXPECT_GT(pose.x, 4.1) << "stopped at the stool, at " << pose.x << "," << pose.y;
  // Detected in every view, the stool is what the base takes for the chair.
  Pose3 always{1.5, 5.0, 0, 0};
  const Decision fooled = run_with_look_alike(1, always);
  ASSERT_EQ(fooled.action, ActionKind::Stop);
  EXPECT_LT(always.x, 4.0) << "the base did not stop at a stool detected as a chair in every view";
}

// A pane of glass fills the lower half of the door: the depth never shows it, so only the
// collisions tell the base that the middle of the door is closed.
Episode run_through_glass_door(SyntheticWorld& world, const ReactiveConfig& config, Decision& last) {
  Episode e(world, Pose3{1.5, 3.0, 0, 0}, config, chair_episode());
  for (; e.step < 400;) {
    last = e.base.step(e.input());
    if (last.action == ActionKind::Stop) break;
    e.apply(last);
  }
  return e;
}

TEST(ReactiveBase, CollisionsMapWhatTheDepthMissedAndTheDoorIsPassed) {
  SyntheticWorld world = two_rooms();
  world.add_unseen_box(Box{3.9, 3.2, 4.2, 3.7, 2.5});
  Decision d;
  Episode e = run_through_glass_door(world, base_config(), d);
  ASSERT_EQ(d.action, ActionKind::Stop) << "no STOP in 400 steps; at " << e.pose.x << "," << e.pose.y;
  EXPECT_EQ(d.stop_reason, StopReason::GoalReached);
  EXPECT_GT(e.base.mapped_collisions(), 0u);
  EXPECT_LE(e.collisions, 12u) << "each blocked heading should be tried about once";

  ReactiveConfig blind = base_config();
  blind.map.mark_collisions = false;
  Decision without;
  Episode f = run_through_glass_door(world, blind, without);
  EXPECT_EQ(f.base.mapped_collisions(), 0u);
  EXPECT_GT(f.collisions, e.collisions) << "without mapping, the base keeps driving into the pane";
}

// A long pane of glass stands between the robot and the chair it sees through it. Each blocked
// move marks a short segment ahead; a path that skirts that segment bends less than the turn
// threshold, so the robot drives into the same spot again. Blocked where it stands, the base
// widens the mark until the path turns away.
TEST(ReactiveBase, BlockedAgainWhereItStandsTheMarkWidens) {
  SyntheticWorld world(8.0);
  world.add_unseen_box(Box{3.0, 1.0, 3.1, 7.0, 2.5});
  world.set_goal("chair", Box{6.0, 3.75, 6.5, 4.25, 0.8});
  Episode e(world, Pose3{2.0, 4.0, 0, 0}, base_config(), chair_episode());
  Decision d;
  int longest_standstill = 0, standstill = 0;
  for (; e.step < 600;) {
    d = e.base.step(e.input());
    if (d.action == ActionKind::Stop) break;
    const Pose3 before = e.pose;
    e.apply(d);
    const bool stood = d.action == ActionKind::MoveForward && before.x == e.pose.x && before.y == e.pose.y;
    standstill = stood ? standstill + 1 : (d.action == ActionKind::MoveForward ? 0 : standstill);
    longest_standstill = std::max(longest_standstill, standstill);
  }
  // A few headings are tried where it stands (the pane is 6 m long); with a mark that never
  // widened the base drove into one spot 38 times and took 422 steps to reach the chair.
  EXPECT_LE(longest_standstill, 15) << "blocked forward moves from one position";
  ASSERT_EQ(d.action, ActionKind::Stop) << "no STOP in 600 steps; at " << e.pose.x << "," << e.pose.y;
  EXPECT_TRUE(world.goal_within(e.pose, 1.0)) << "stopped at " << e.pose.x << "," << e.pose.y;
}

// The robot stands 0.97 m from the chair (beyond the 0.9 m stop distance, within the 1.0 m
// success distance) and every forward move is blocked (furniture around the chair that the depth
// does not show). Blocked on its way in, it stops there rather than push until the step limit.
TEST(ReactiveBase, BlockedWithinTheSuccessDistanceItStops) {
  SyntheticWorld world(8.0);
  const Box chair{5.0, 3.75, 5.5, 4.25, 0.8};
  world.set_goal("chair", chair);
  Episode e(world, Pose3{chair.x0 - 0.97, 4.0, 0, 0}, base_config(), chair_episode());
  Decision d;
  for (; e.step < 150; ++e.step) {
    d = e.base.step(e.input());
    if (d.action == ActionKind::Stop) break;
    if (d.action == ActionKind::MoveForward)
      ++e.collisions;  // blocked where it stands
    else
      world.apply(d.action, e.pose, e.collisions);
  }
  ASSERT_EQ(d.action, ActionKind::Stop) << "no STOP in 150 steps";
  EXPECT_EQ(d.stop_reason, StopReason::GoalReached);
  EXPECT_TRUE(world.goal_within(e.pose, 1.0));
}

TEST(ReactiveBase, EmptyClosedRoomEndsWithNoFrontierAfterARescanTrigger) {
  SyntheticWorld world(3.0);
  Episode e(world, Pose3{1.5, 1.5, 0, 0}, base_config(), chair_episode());
  Decision d;
  size_t exhaustion_triggers = 0;
  for (; e.step < 200; ) {
    const PerceptionOutput out = e.base.perceive(e.input());
    for (const auto& t : out.triggers) exhaustion_triggers += t.kind == TriggerKind::FrontierExhaustion;
    d = e.base.decide();
    if (d.action == ActionKind::Stop) break;
    e.apply(d);
  }
  ASSERT_EQ(d.action, ActionKind::Stop);
  EXPECT_EQ(d.stop_reason, StopReason::NoFrontier);
  EXPECT_GE(exhaustion_triggers, 1u);
  EXPECT_EQ(d.counters.rescans_fired, exhaustion_triggers);
  EXPECT_EQ(d.counters.triggers, exhaustion_triggers);
}

TEST(ReactiveBase, InitialScanTurnsAFullCircle) {
  SyntheticWorld world(8.0);
  Episode e(world, Pose3{4, 4, 0, 0}, base_config(), chair_episode());
  for (int i = 0; i < 12; ++i) {
    const Decision d = e.base.step(e.input());
    EXPECT_EQ(d.action, ActionKind::TurnLeft);
    EXPECT_EQ(d.trace.mode, ControlMode::Scan);
    e.apply(d);
  }
}

TEST(ReactiveBase, MalformedInputIsReportedAndStillAnswered) {
  SyntheticWorld world(8.0);
  Episode e(world, Pose3{4, 4, 0, 0}, base_config(), chair_episode());
  StepInput in = e.input();
  std::vector<uint16_t> short_depth(100, 1000);
  in.depth_mm = short_depth;
  PerceptionOutput out = e.base.perceive(in);
  ASSERT_FALSE(out.input_errors.empty());
  EXPECT_NE(out.input_errors[0].find("depth has 100 values"), std::string::npos);
  EXPECT_EQ(e.base.decide().action, ActionKind::TurnLeft);

  in = e.input();
  in.pose.x = NAN;
  out = e.base.perceive(in);
  ASSERT_FALSE(out.input_errors.empty());
  EXPECT_NE(out.input_errors[0].find("pose is not finite"), std::string::npos);
  e.base.decide();

  in = e.input();
  in.detections.push_back(DetectionInput{"chair", 0.9f, BoxPx{-5, 0, 400, 10}, 0});
  out = e.base.perceive(in);
  ASSERT_EQ(out.input_errors.size(), 1u);
  EXPECT_NE(out.input_errors[0].find("outside"), std::string::npos);
  EXPECT_GT(e.base.current_floor().occupancy.explored_m2(), 0.0);  // the rest of the frame was used
  e.base.decide();

  in = e.input();
  const std::vector<uint8_t> garbage{1, 2, 3, 4};
  in.rgb = garbage;
  in.pose.yaw = 2.0;  // far enough from the last keyframe to want a new one
  out = e.base.perceive(in);
  ASSERT_FALSE(out.input_errors.empty());
  EXPECT_NE(out.input_errors[0].find("rgb jpeg"), std::string::npos);
  EXPECT_TRUE(out.keyframes.empty());
  e.base.decide();
}

// The gate is asked once per instance and evidence: a rejected chair's detections are dropped
// and an accepted one's fused without a call, until the robot comes closer by the margin.
TEST(ReactiveBase, GatePathFusesOnlyAcceptedOrUnansweredCandidatesAndKeepsEachVerdict) {
  SyntheticWorld world(8.0);
  world.set_goal("chair", Box{5.5, 3.8, 5.9, 4.2, 0.8});
  Episode e(world, Pose3{2.3, 4.0, 0, 0}, base_config(), chair_episode());
  e.base.set_gate_present(true);
  // One step from `x`; `verdict` answers the step's request, if one is expected.
  auto candidate_step = [&](double x, bool request_expected, std::optional<GateOutcome> verdict) {
    e.pose.x = x;
    const PerceptionOutput out = e.base.perceive(e.input());
    EXPECT_EQ(out.gate_requests.size(), request_expected ? 1u : 0u) << "from x = " << x;
    if (!out.gate_requests.empty()) {
      const GateCandidate& c = out.gate_requests[0];
      EXPECT_FALSE(c.crop_jpeg.empty());
      EXPECT_NEAR(c.x, 5.6, 0.2) << "the instance's points' centroid";
      EXPECT_FALSE(c.points.empty());
      EXPECT_LE(c.points.size(), kGatePointsMax);
      for (const InstancePoint& p : c.points) EXPECT_GE(p.x, 5.45f) << "a point off the chair";
      if (verdict) e.base.resolve_gate(c.candidate_id, *verdict);
    }
    e.base.decide();
  };
  candidate_step(2.3, true, GateOutcome::Rejected);
  EXPECT_EQ(e.base.current_floor().goals.point_count(), 0u);
  candidate_step(2.3, false, std::nullopt);  // the same evidence: dropped without a call
  EXPECT_EQ(e.base.current_floor().goals.point_count(), 0u);
  EXPECT_EQ(e.base.verdicts_reused(), 1u);
  candidate_step(3.5, true, GateOutcome::Accepted);  // 1.2 m closer: asked again
  const size_t after_accept = e.base.current_floor().goals.point_count();
  EXPECT_GT(after_accept, 0u);
  candidate_step(3.5, false, std::nullopt);  // fused on the kept verdict
  const size_t after_reuse = e.base.current_floor().goals.point_count();
  EXPECT_GT(after_reuse, after_accept);
  EXPECT_EQ(e.base.verdicts_reused(), 2u);
  candidate_step(4.6, true, std::nullopt);  // closer again; no verdict by the decision: fail-open
  EXPECT_GT(e.base.current_floor().goals.point_count(), after_reuse);
  const SlowLayerCounters& c = e.base.counters();
  EXPECT_EQ(c.gate_calls, 3u);
  EXPECT_EQ(c.gate_vetoes, 1u);
  EXPECT_EQ(c.gate_fail_open, 1u);
  EXPECT_EQ(e.base.ungated_fusions(), 0u);
  EXPECT_EQ(e.base.gate_ledger().instances(), 1u);
}

// A chair behind a low table, approached from the table's side. The chair's box holds the
// table's top and front at about the chair's depth; its mask holds the chair only.
struct ChairBehindTable {
  Box chair{5.0, 3.75, 5.5, 4.25, 0.8};
  Box table{4.45, 3.7, 4.95, 4.3, 0.45};
  SyntheticWorld world{8.0};       // what the depth shows
  SyntheticWorld chair_only{8.0};  // what the detector boxes: the chair whole
  ChairBehindTable() {
    world.add_box(table);
    world.set_goal("chair", chair);
    chair_only.set_goal("chair", chair);
  }

  // The segmenter's mask: the box's pixels whose depth lands on the chair, grown by `leak_px`
  // (a boundary error: a MobileSAM mask's edge strays onto the table before the chair).
  std::vector<uint32_t> chair_mask(const CameraModel& cam, const Pose3& pose, const std::vector<uint16_t>& depth,
                                   const BoxPx& box, int leak_px) const {
    const int w = box.x1 - box.x0, h = box.y1 - box.y0;
    std::vector<uint8_t> exact;
    for (int v = box.y0; v < box.y1; ++v)
      for (int u = box.x0; u < box.x1; ++u) {
        const uint16_t mm = depth[static_cast<size_t>(v) * cam.width + u];
        const Eigen::Vector3d p = back_project(cam, pose, u, v, mm * 0.001);
        exact.push_back(mm > 0 && p.x() >= chair.x0 - 0.05 && p.x() <= chair.x1 + 0.05 && p.y() >= chair.y0 - 0.05 &&
                        p.y() <= chair.y1 + 0.05 && p.z() > 0.02 && p.z() <= chair.height + 0.05);
      }
    std::vector<uint8_t> grown(exact.size(), 0);
    for (int r = 0; r < h; ++r)
      for (int c = 0; c < w; ++c)
        for (int dr = -leak_px; dr <= leak_px && !grown[static_cast<size_t>(r) * w + c]; ++dr)
          for (int dc = -leak_px; dc <= leak_px; ++dc) {
            const int rr = r + dr, cc = c + dc;
            if (rr >= 0 && cc >= 0 && rr < h && cc < w && exact[static_cast<size_t>(rr) * w + cc]) {
              grown[static_cast<size_t>(r) * w + c] = 1;
              break;
            }
          }
    return testing::encode_mask(grown);
  }

  // Runs the base until it stops (or 400 steps); detections carry a mask unless `masks` is
  // None, leaking `kLeakPx` into what surrounds the chair when Leaky.
  enum class Masks { None, Exact, Leaky };
  static constexpr int kLeakPx = 3;  // at 160 px across: 12 px of a 640 px image
  Decision run(Masks masks, Pose3& pose) const {
    ReactiveBase base(base_config(), chair_episode());
    const CameraModel cam = testing::test_camera();
    const std::vector<uint8_t> rgb = testing::grey_jpeg(160, 120);
    std::vector<uint16_t> depth;
    uint64_t collisions = 0;
    Decision d;
    for (long step = 0; step < 400; ++step) {
      StepInput in = world.step_input(cam, pose, step, collisions, rgb, depth);
      in.detections.clear();
      if (auto seen = chair_only.detect_goal(cam, pose, chair_only.render_depth(cam, pose))) {
        if (masks != Masks::None)
          seen->mask_runs = chair_mask(cam, pose, depth, seen->box, masks == Masks::Leaky ? kLeakPx : 0);
        in.detections.push_back(*seen);
      }
      in.image_text_score = in.detections.empty() ? 0.3f : 0.9f;
      d = base.step(in);
      if (d.action == ActionKind::Stop) break;
      world.apply(d.action, pose, collisions);
    }
    return d;
  }
};

TEST(ReactiveBase, AnOccluderInFrontOfTheObjectIsNotTheObject) {
  const ChairBehindTable scene;
  for (const auto masks : {ChairBehindTable::Masks::Exact, ChairBehindTable::Masks::Leaky}) {
    Pose3 pose{1.5, 4.0, 0, 0};
    const Decision d = scene.run(masks, pose);
    const char* kind = masks == ChairBehindTable::Masks::Exact ? "exact masks" : "leaky masks";
    ASSERT_EQ(d.action, ActionKind::Stop) << kind << ": no STOP in 400 steps; at " << pose.x << "," << pose.y;
    EXPECT_EQ(d.stop_reason, StopReason::GoalReached) << kind;
    EXPECT_TRUE(scene.world.goal_within(pose, 1.0))
        << kind << ": stopped at " << pose.x << "," << pose.y << ", beyond the success distance of the chair";
  }
  // Without masks the table counts as the chair: the base stops short of it.
  Pose3 boxed{1.5, 4.0, 0, 0};
  const Decision without = scene.run(ChairBehindTable::Masks::None, boxed);
  ASSERT_EQ(without.action, ActionKind::Stop);
  EXPECT_FALSE(scene.world.goal_within(boxed, 1.0)) << "stopped at " << boxed.x << "," << boxed.y;
}

TEST(ReactiveBase, ContactStallGoesTierZeroThenEscalatesOnce) {
  SyntheticWorld world(8.0);
  ReactiveConfig config = base_config();
  config.triggers.displacement_window = 1000;  // isolate the contact detector
  Episode e(world, Pose3{4, 4, 0, 0}, config, chair_episode());
  std::vector<long> published;
  uint64_t all_triggers = 0;
  // Scripted contact: two stalls of a collision per step, 20–30 and 40–46.
  for (; e.step < 60; ++e.step) {
    if ((e.step >= 20 && e.step <= 30) || (e.step >= 40 && e.step <= 46)) ++e.collisions;
    const PerceptionOutput out = e.base.perceive(e.input());
    all_triggers += out.triggers.size();
    for (const auto& t : out.triggers) {
      if (t.kind == TriggerKind::ContactStall) published.push_back(e.step);
      EXPECT_FALSE(t.floors.empty());
    }
    e.base.decide();
  }
  EXPECT_EQ(e.base.detector_firings(TriggerKind::ContactStall), 2u);  // latched: one event per stall
  EXPECT_EQ(e.base.tier0_recoveries(), 1u);  // the first: suppress and replan, no call
  EXPECT_EQ(published, (std::vector<long>{42}));  // the second, soon after: escalated and published
  EXPECT_EQ(e.base.counters().triggers, all_triggers);  // every published trigger is counted
}

// A target that is no frontier (the rescan's overlooked passage) is followed to its point.
TEST(ReactiveBase, PersistentTargetIsFollowedUntilReached) {
  SyntheticWorld world(8.0);
  Episode e(world, Pose3{2, 4, 0, 0}, base_config(), chair_episode());
  for (int i = 0; i < 12; ++i) e.apply(e.base.step(e.input()));  // the initial scan
  DeliberatorCommand command;
  command.kind = CommandKind::PersistentTarget;
  command.target_x = 5.0;
  command.target_y = 4.0;
  command.validity_steps = 40;
  command.calls = 2;
  command.image_calls = 1;
  e.base.perceive(e.input());
  e.base.apply_command(TriggerKind::FrontierExhaustion, command);
  Decision d = e.base.decide();
  EXPECT_EQ(d.trace.mode, ControlMode::PersistentTarget);
  EXPECT_EQ(d.counters.calls, 2u);
  EXPECT_EQ(d.counters.image_calls, 1u);
  for (int i = 0; i < 30 && d.trace.mode == ControlMode::PersistentTarget; ++i) {
    e.apply(d);
    d = e.base.step(e.input());
  }
  EXPECT_LT(std::hypot(e.pose.x - 5.0, e.pose.y - 4.0), 0.6);
}

// The distance gate is asked at every frontier choice, not only the first after the scan: when
// the followed frontier is reached or has gone, the next choice is one too (paper, "Distant
// frontiers"). With d_far = 0 every frontier is far, so every choice (≥ 15 steps apart) triggers.
// Three rooms off a 10 m hall and no chair anywhere: exploring it takes many frontier choices.
SyntheticWorld three_rooms() {
  SyntheticWorld world(10.0);
  world.add_box(Box{0.0, 4.0, 3.0, 4.1, 2.5});
  world.add_box(Box{4.0, 4.0, 10.0, 4.1, 2.5});
  world.add_box(Box{5.0, 0.0, 5.1, 4.0, 2.5});
  world.add_box(Box{0.0, 7.0, 6.0, 7.1, 2.5});
  world.add_box(Box{7.0, 7.0, 10.0, 7.1, 2.5});
  return world;
}

// The frontier the slow layer chose is pursued while it is a frontier: once the robot has seen
// what lay behind it (no frontier is left there), the base chooses again, short of its point.
TEST(ReactiveBase, AChosenFrontierIsPursuedUntilItIsExplored) {
  SyntheticWorld world = three_rooms();
  Episode e(world, Pose3{2, 2, 0, 0}, base_config(), chair_episode());
  for (int i = 0; i < 12; ++i) e.apply(e.base.step(e.input()));  // the initial scan
  e.base.perceive(e.input());
  const auto& frontiers = e.base.current_floor().frontiers;
  ASSERT_FALSE(frontiers.empty());
  const Frontier chosen = *std::max_element(frontiers.begin(), frontiers.end(), [](const Frontier& a, const Frontier& b) {
    return a.distance_m < b.distance_m;
  });
  DeliberatorCommand command;
  command.kind = CommandKind::PersistentTarget;
  command.target_x = chosen.waypoint.x();
  command.target_y = chosen.waypoint.y();
  command.validity_steps = 300;
  e.base.apply_command(TriggerKind::DistantFrontier, command);
  Decision d = e.base.decide();
  ASSERT_EQ(d.trace.mode, ControlMode::PersistentTarget);
  int steps = 0;
  for (; steps < 300 && d.trace.mode == ControlMode::PersistentTarget; ++steps) {
    e.apply(d);
    d = e.base.step(e.input());
  }
  EXPECT_LT(steps, 300) << "still on the chosen frontier's point";
  const double left_at = std::hypot(e.pose.x - chosen.waypoint.x(), e.pose.y - chosen.waypoint.y());
  EXPECT_GT(left_at, base_config().frontiers.reached_radius_m) << "went all the way to its point";
  for (const Frontier& f : e.base.current_floor().frontiers) {
    EXPECT_GT((f.waypoint - chosen.waypoint).norm(), base_config().frontiers.match_radius_m) << "the frontier is still there";
  }
}

TEST(ReactiveBase, EveryFrontierChoiceAsksTheDistanceGate) {
  SyntheticWorld world = three_rooms();
  ReactiveConfig config = base_config();
  config.triggers.far_distance_m = 0.0;
  Episode e(world, Pose3{1.5, 5.5, 0, 0}, config, chair_episode());
  std::vector<long> choices;
  int after_a_reached_or_gone_frontier = 0;  // triggers with no stall (which clears the target) since the last
  uint64_t stalls = 0;
  for (; e.step < 300;) {
    const PerceptionOutput out = e.base.perceive(e.input());
    for (const auto& t : out.triggers) {
      if (t.kind != TriggerKind::DistantFrontier) continue;
      if (!choices.empty() && e.base.tier0_recoveries() == stalls) ++after_a_reached_or_gone_frontier;
      stalls = e.base.tier0_recoveries();
      choices.push_back(t.step);
    }
    const Decision d = e.base.decide();
    if (d.action == ActionKind::Stop) break;
    e.apply(d);
  }
  EXPECT_GE(after_a_reached_or_gone_frontier, 2) << "only the first choice, and those after a stall, asked the gate";
  for (size_t i = 1; i < choices.size(); ++i) EXPECT_GE(choices[i] - choices[i - 1], 15);
}

// Each trigger keeps the base's own answer (the argmax frontier and its value) and what the
// slow layer made of it, for the audit of model choice against argmax.
TEST(ReactiveBase, TriggerOutcomesRecordArgmaxAgainstTheCommand) {
  SyntheticWorld world = three_rooms();
  ReactiveConfig config = base_config();
  config.triggers.far_distance_m = 0.0;
  Episode e(world, Pose3{1.5, 5.5, 0, 0}, config, chair_episode());
  int answered = 0;
  for (; e.step < 300 && answered < 2;) {
    const PerceptionOutput out = e.base.perceive(e.input());
    for (const auto& t : out.triggers) {
      if (t.kind != TriggerKind::DistantFrontier) continue;
      if (answered == 0) {
        // Commit to the lowest-valued frontier: a choice argmax would not make (when there are two).
        const auto low = std::min_element(t.frontiers.begin(), t.frontiers.end(),
                                          [](const auto& a, const auto& b) { return a.value < b.value; });
        DeliberatorCommand command;
        command.kind = CommandKind::PersistentTarget;
        command.target_x = low->x, command.target_y = low->y;
        command.validity_steps = 20;
        command.calls = 2, command.image_calls = 1, command.think_s = 4.5;
        e.base.apply_command(t.kind, command);
        const TriggerOutcome& o = e.base.trigger_outcomes().back();
        EXPECT_EQ(o.resolution, TriggerResolution::Command);
        EXPECT_EQ(o.model_choice, "frontier " + std::to_string(low->id));
        ASSERT_TRUE(o.model_value);
        EXPECT_FLOAT_EQ(static_cast<float>(*o.model_value), low->value);
        const auto best = std::max_element(t.frontiers.begin(), t.frontiers.end(),
                                           [](const auto& a, const auto& b) { return a.value < b.value; });
        ASSERT_TRUE(o.base_value);
        EXPECT_FLOAT_EQ(static_cast<float>(*o.base_value), best->value);
        EXPECT_EQ(o.calls, 2u);
        EXPECT_EQ(o.image_calls, 1u);
      } else {
        e.base.note_fallback(FallbackCause::Budget);
        const TriggerOutcome& o = e.base.trigger_outcomes().back();
        EXPECT_EQ(o.resolution, TriggerResolution::Fallback);
        EXPECT_EQ(o.fallback, FallbackCause::Budget);
        EXPECT_TRUE(o.model_choice.empty());
      }
      ++answered;
    }
    const Decision d = e.base.decide();
    if (d.action == ActionKind::Stop) break;
    e.apply(d);
  }
  ASSERT_EQ(answered, 2);
  EXPECT_EQ(e.base.trigger_outcomes().front().base_choice.rfind("frontier ", 0), 0u);
}

TEST(ReactiveConfigFile, WrongValueNamesKeyAndRange) {
  const std::string text =
      "map: {resolution_m: 0.05, size_m: 60, depth_stride: 0, obstacle_min_height_m: 0.15,"
      " obstacle_max_height_m: 1.6, agent_radius_m: 0.18, mark_collisions: true,"
      " collision_mark_half_width_m: 0.09}\n";
  try {
    load_reactive_config(Config::parse(text, "reactive_base.yaml"));
    FAIL() << "accepted depth_stride 0";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("map.depth_stride"), std::string::npos) << what;
    EXPECT_NE(what.find("reactive_base.yaml"), std::string::npos) << what;
  }
  EXPECT_NO_THROW(base_config());
}

}  // namespace
}  // namespace fsnav::reactive_base
