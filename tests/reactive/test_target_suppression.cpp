// TargetSuppression: what the base keeps away from, per floor and until when.
#include <gtest/gtest.h>

#include "fsnav/reactive_base/target_suppression.hpp"

namespace fsnav::reactive_base {
namespace {

TEST(TargetSuppression, ASuppressionHoldsOnItsFloorWithinItsRadiusUntilItsStep) {
  TargetSuppression s;
  s.suppress(Eigen::Vector2d(1, 1), 0.5, 20, /*floor=*/0, /*step=*/10);
  EXPECT_TRUE(s.suppressed(Eigen::Vector2d(1.4, 1), 0, 10));
  EXPECT_FALSE(s.suppressed(Eigen::Vector2d(1.6, 1), 0, 10)) << "outside the radius";
  EXPECT_FALSE(s.suppressed(Eigen::Vector2d(1, 1), 1, 10)) << "floors share x and y";
  EXPECT_TRUE(s.suppressed(Eigen::Vector2d(1, 1), 0, 19));
  EXPECT_FALSE(s.suppressed(Eigen::Vector2d(1, 1), 0, 20)) << "expired at its step";
}

TEST(TargetSuppression, LiftingTemporarySuppressionsKeepsTheDisabledRegions) {
  TargetSuppression s;
  s.suppress(Eigen::Vector2d(0, 0), 1.0, TargetSuppression::kForever, 0, 0);
  EXPECT_FALSE(s.lift_temporary(0, 5)) << "a disabled region is not the base's to lift";
  s.suppress(Eigen::Vector2d(5, 5), 1.0, 50, 0, 5);
  s.suppress(Eigen::Vector2d(5, 5), 1.0, 50, 1, 5);
  EXPECT_TRUE(s.lift_temporary(0, 6));
  EXPECT_FALSE(s.suppressed(Eigen::Vector2d(5, 5), 0, 6));
  EXPECT_TRUE(s.suppressed(Eigen::Vector2d(5, 5), 1, 6)) << "only this floor's are lifted";
  EXPECT_TRUE(s.suppressed(Eigen::Vector2d(0, 0), 0, 1000));
}

TEST(TargetSuppression, ATargetLiftsTheSuppressionsThatReachNearIt) {
  TargetSuppression s;
  s.suppress(Eigen::Vector2d(0, 0), 0.5, 100, 0, 0);
  s.suppress(Eigen::Vector2d(3, 0), 0.5, 100, 0, 0);
  s.lift_near(Eigen::Vector2d(1.0, 0), 0, /*margin_m=*/0.6);  // reaches 1.1 m: the first only
  EXPECT_FALSE(s.suppressed(Eigen::Vector2d(0, 0), 0, 1));
  EXPECT_TRUE(s.suppressed(Eigen::Vector2d(3, 0), 0, 1));
}

TEST(TargetSuppression, ANewSuppressionDropsTheExpiredOnes) {
  TargetSuppression s;
  s.suppress(Eigen::Vector2d(0, 0), 0.5, 10, 0, 0);
  s.suppress(Eigen::Vector2d(2, 0), 0.5, 30, 0, 10);  // the first expired at step 10
  EXPECT_FALSE(s.lift_temporary(0, 40)) << "nothing in force at 40";
  EXPECT_TRUE(s.lift_temporary(0, 20)) << "the second, in force at 20";
}

}  // namespace
}  // namespace fsnav::reactive_base
