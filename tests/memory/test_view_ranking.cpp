// s(k) = cos(Δβ) − λ·d under the FOV gate |Δβ| ≤ HFOV/2 and the distance band.
#include <gtest/gtest.h>

#include "memory_fixtures.hpp"

namespace {

using namespace fsnav;
using namespace fsnav::memory_store;

const double kHfov = 79.0 * M_PI / 180.0;

RetrievalSettings settings() { return RetrievalSettings{}; }  // λ 0.1/m, band [0.5, 5] m

TEST(ViewRanking, ScoreIsCosineOfBearingOffsetMinusLambdaDistance) {
  // Query 3 m ahead and 1 m left of a view facing +x.
  const ViewScore s = score_view(Pose2{0, 0, 0}, kHfov, 3.0, 1.0, settings());
  EXPECT_TRUE(s.admitted);
  EXPECT_NEAR(s.bearing_offset_rad, std::atan2(1.0, 3.0), 1e-12);
  EXPECT_NEAR(s.distance_m, std::sqrt(10.0), 1e-12);
  EXPECT_NEAR(s.score, std::cos(std::atan2(1.0, 3.0)) - 0.1 * std::sqrt(10.0), 1e-12);
}

TEST(ViewRanking, FieldOfViewGateExcludesViewsLookingElsewhere) {
  // Half-FOV is 39.5°: 39° in, 40° out, behind out; the offset wraps across ±π.
  auto offset_deg = [](double deg) {
    const double a = deg * M_PI / 180.0;
    return score_view(Pose2{0, 0, 0}, kHfov, 2.0 * std::cos(a), 2.0 * std::sin(a), settings());
  };
  EXPECT_TRUE(offset_deg(39.0).admitted);
  EXPECT_TRUE(offset_deg(-39.0).admitted);
  EXPECT_FALSE(offset_deg(40.0).admitted);
  EXPECT_FALSE(offset_deg(-40.0).admitted);
  EXPECT_FALSE(offset_deg(180.0).admitted);
  const ViewScore wrapped = score_view(Pose2{0, 0, M_PI - 0.1}, kHfov, -2.0, -0.2, settings());
  EXPECT_TRUE(wrapped.admitted) << "heading near +π, query just across -π";
}

TEST(ViewRanking, DistanceBandExcludesTooNearAndTooFar) {
  EXPECT_FALSE(score_view(Pose2{0, 0, 0}, kHfov, 0.3, 0.0, settings()).admitted);  // inside min 0.5 m
  EXPECT_TRUE(score_view(Pose2{0, 0, 0}, kHfov, 0.5, 0.0, settings()).admitted);
  EXPECT_TRUE(score_view(Pose2{0, 0, 0}, kHfov, 5.0, 0.0, settings()).admitted);
  EXPECT_FALSE(score_view(Pose2{0, 0, 0}, kHfov, 5.2, 0.0, settings()).admitted);  // beyond max 5 m
}

TEST(ViewRanking, RanksAHandCaseInScoreOrderAndDropsWhatTheGatesExclude) {
  KeyframeStore store(100);
  const double qx = 5.0, qy = 5.0;
  // Scores toward (5, 5), λ = 0.1:
  store.insert(fixtures::keyframe(1, 0, 3.0, 5.0, 0.0));           // d 2, Δβ 0    -> 0.800
  store.insert(fixtures::keyframe(2, 0, 1.0, 5.0, 0.0));           // d 4, Δβ 0    -> 0.600
  store.insert(fixtures::keyframe(3, 0, 3.0, 5.0, 0.5));           // d 2, Δβ -0.5 -> 0.678
  store.insert(fixtures::keyframe(4, 0, 5.0, 3.0, M_PI / 2));      // d 2, Δβ 0    -> 0.800 (id breaks the tie)
  store.insert(fixtures::keyframe(5, 0, 3.0, 5.0, M_PI));          // facing away: gated out
  store.insert(fixtures::keyframe(6, 0, -2.0, 5.0, 0.0));          // d 7: outside the band
  store.insert(fixtures::keyframe(7, 1, 3.0, 5.0, 0.0));           // another floor
  const std::vector<KeyframeId> candidates{7, 6, 5, 4, 3, 2, 1, 3, 99};  // duplicates and an unknown id
  const auto ranked = rank_views(candidates, store, 0, qx, qy, settings(), 10);
  ASSERT_EQ(ranked.size(), 4u);
  EXPECT_EQ(ranked[0].id, 1u);
  EXPECT_EQ(ranked[1].id, 4u);
  EXPECT_EQ(ranked[2].id, 3u);
  EXPECT_EQ(ranked[3].id, 2u);
  EXPECT_NEAR(ranked[2].score, std::cos(0.5) - 0.2, 1e-12);
  EXPECT_EQ(rank_views(candidates, store, 0, qx, qy, settings(), 2).size(), 2u);
}

}  // namespace
