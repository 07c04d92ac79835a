// The success rules, the near-miss class and the end-of-episode distances on hand-made
// buildings whose distances are computed by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "fsnav/sim_bridge/running_episode.hpp"
#include "fsnav/episodes/episodes.hpp"
#include "sim_fixtures.hpp"

using namespace fsnav::sim_bridge;
namespace building = fsnav::building;
using namespace fsnav::sim_bridge::testing;

namespace {

// A 6 × 3 m room, a bed against its south wall (x 4.5–5.5, y 0.05–1.0) and a solid wall
// x 3.9–4.0, y 0–1.5 west of the bed: from (3.6, 0.5), 0.9 m from the bed, the wall hides
// every face of the bed; the robot walks round the wall's north end to see it.
building::Building bed_behind_a_wall() {
  building::Building b = box_room(6.0, 3.0);
  b.objects.push_back({1, "bed", 0, 4.5, 0.05, 5.5, 1.0, 0.0, 0.6});
  building::Floor& f = b.floors[0];
  for (int r = 0; r < f.rows(); ++r)
    for (int c = 0; c < f.cols(); ++c) {
      const auto p = f.grid.cell_center({r, c});
      if (b.objects[0].distance_to(p.x(), p.y()) == 0.0) f.navigable.at(r, c) = 0;
      if (p.x() > 3.9 && p.x() < 4.0 && p.y() < 1.5) {
        f.navigable.at(r, c) = 0;
        f.solid.at(r, c) = 1;
      }
    }
  building::derive_masks(b);
  return b;
}

// Starts at (x, y) facing +x and stops at once, claiming the goal.
EpisodeScore stop_at(const building::Building& b, double x, double y, SuccessRule rule) {
  CameraParams camera;
  camera.width = 64, camera.height = 48;
  Renderer renderer(b, camera);
  Perception perception{PerceptionParams{}};
  EpisodeSetup setup{"e", "bed", 0, x, y, 0.0, 500, 1, rule};
  auto episode = Episode::start(b, renderer, perception, setup);
  EXPECT_TRUE(episode) << (episode ? "" : episode.error());
  if (!episode) return {};
  (*episode)->observe();
  (*episode)->apply(Action::Stop, StopReason::GoalReached);
  EXPECT_TRUE((*episode)->finished());
  return (*episode)->score();
}

TEST(SimSuccessRule, StopNearTheBedBehindAWallSucceedsOnlyUnderTheFootprintRule) {
  const building::Building b = bed_behind_a_wall();
  const EpisodeScore semexp = stop_at(b, 3.625, 0.525, SuccessRule::SemexpFootprint);
  EXPECT_TRUE(semexp.success);
  EXPECT_EQ(semexp.failure, Failure::None);
  EXPECT_EQ(semexp.dts_m, 0.0);
  EXPECT_NEAR(semexp.goal_distance_m, 0.875, 1e-9);

  const EpisodeScore habitat = stop_at(b, 3.625, 0.525, SuccessRule::HabitatViewPoint);
  EXPECT_FALSE(habitat.success);
  // No view point of the bed this side of the wall: the nearest lies round its north end,
  // at least 0.975 m further north.
  EXPECT_GT(habitat.dts_m, 0.975);
  EXPECT_EQ(habitat.failure, Failure::NearMiss);  // 0.875 m from the bed, within 2 × 1.0 m
  EXPECT_NEAR(habitat.end_x, 3.625, 1e-9);
  EXPECT_NEAR(habitat.end_y, 0.525, 1e-9);
  EXPECT_EQ(habitat.end_floor, 0);
}

TEST(SimSuccessRule, ViewPointToleranceSucceedsJustOutsideTheFootprintDistance) {
  const building::Building b = corridor_with_bed();
  // The cell centred at x = 3.975 is 1.025 m from the bed: not in the footprint region, but
  // 0.05 m of geodesic from the view point centred at x = 4.025 (0.975 m from the bed).
  const EpisodeScore habitat = stop_at(b, 3.975, 0.625, SuccessRule::HabitatViewPoint);
  EXPECT_TRUE(habitat.success);
  EXPECT_EQ(habitat.dts_m, 0.0);
  const EpisodeScore semexp = stop_at(b, 3.975, 0.625, SuccessRule::SemexpFootprint);
  EXPECT_FALSE(semexp.success);
  EXPECT_NEAR(semexp.dts_m, 0.05, 1e-4);
  EXPECT_EQ(semexp.failure, Failure::NearMiss);
}

TEST(SimSuccessRule, GeodesicToSuccessFollowsTheRule) {
  const building::Building b = corridor_with_bed();
  CameraParams camera;
  camera.width = 64, camera.height = 48;
  Renderer renderer(b, camera);
  Perception perception{PerceptionParams{}};
  // From x = 1.025: 3.0 m to the view point at 4.025, and to the footprint region's first
  // cell (the same cell: its centre is 0.975 m from the bed, the one before 1.025 m).
  for (SuccessRule rule : {SuccessRule::HabitatViewPoint, SuccessRule::SemexpFootprint}) {
    auto e = Episode::start(b, renderer, perception, {"e", "bed", 0, 1.025, 0.625, 0.0, 500, 1, rule});
    ASSERT_TRUE(e) << e.error();
    EXPECT_NEAR((*e)->geodesic_m(), 3.0, 1e-4) << to_string(rule);
  }
  // Behind the wall: the footprint region is right there, the view points are round the wall.
  const building::Building walled = bed_behind_a_wall();
  Renderer walled_renderer(walled, camera);
  auto semexp = Episode::start(walled, walled_renderer, perception,
                               {"e", "bed", 0, 3.125, 0.525, 0.0, 500, 1, SuccessRule::SemexpFootprint});
  auto habitat = Episode::start(walled, walled_renderer, perception,
                                {"e", "bed", 0, 3.125, 0.525, 0.0, 500, 1, SuccessRule::HabitatViewPoint});
  ASSERT_TRUE(semexp && habitat);
  EXPECT_NEAR((*semexp)->geodesic_m(), 0.4, 1e-4);  // to the cell centred 0.975 m from the bed
  EXPECT_GT((*habitat)->geodesic_m(), 1.3);         // round the wall's end at y = 1.5
}

TEST(SimNearMiss, BoundIsTwiceTheSuccessDistanceFromTheBox) {
  const building::Building b = corridor_with_bed();
  // 1.975 m from the bed: a near miss; 2.025 m: a false positive.
  const EpisodeScore near = stop_at(b, 3.025, 0.625, SuccessRule::HabitatViewPoint);
  EXPECT_EQ(near.failure, Failure::NearMiss);
  EXPECT_NEAR(near.goal_distance_m, 1.975, 1e-9);
  EXPECT_NEAR(near.dts_m, 1.0, 1e-4);  // geodesic to the view point at x = 4.025
  const EpisodeScore far = stop_at(b, 2.975, 0.625, SuccessRule::HabitatViewPoint);
  EXPECT_EQ(far.failure, Failure::FalsePositive);
  EXPECT_NEAR(far.goal_distance_m, 2.025, 1e-9);
}

TEST(SimNearMiss, OnlyAGoalStopCanBeANearMiss) {
  EXPECT_EQ(classify_failure(false, true, StopReason::GoalReached, false, true), Failure::NearMiss);
  EXPECT_EQ(classify_failure(false, true, StopReason::GoalReached, true, false), Failure::FalsePositive);
  // A STOP for lack of frontiers, or the step cap, near the goal is not a claim of it.
  EXPECT_EQ(classify_failure(false, true, StopReason::NoFrontier, false, true), Failure::NoFrontier);
  EXPECT_EQ(classify_failure(false, false, StopReason::None, false, true), Failure::StepOut);
  EXPECT_EQ(classify_failure(true, true, StopReason::GoalReached, true, true), Failure::None);
}

TEST(SimSuccessRule, NamesRoundTripAndMatchTheEpisodeFormat) {
  EXPECT_STREQ(to_string(SuccessRule::HabitatViewPoint), fsnav::episodes::kRuleViewPoint);
  EXPECT_STREQ(to_string(SuccessRule::SemexpFootprint), fsnav::episodes::kRuleFootprint);
  EXPECT_EQ(success_rule_from_string("semexp_footprint"), SuccessRule::SemexpFootprint);
  EXPECT_EQ(success_rule_from_string("habitat_view_point"), SuccessRule::HabitatViewPoint);
  EXPECT_FALSE(success_rule_from_string("footprint"));
}

}  // namespace
