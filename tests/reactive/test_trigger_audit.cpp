// TriggerAudit: both sides' answers to a trigger in the same words, and which trigger a
// command or a fallback resolves.
#include <gtest/gtest.h>

#include <cmath>

#include "fsnav/reactive_base/trigger_audit.hpp"

namespace fsnav::reactive_base {
namespace {

TEST(TriggerAudit, HeadingsAreWordedInWholeTurnsRelativeToTheRobot) {
  EXPECT_EQ(heading_words(0.0, 0.0), "heading +0");
  EXPECT_EQ(heading_words(M_PI / 2 + 0.1, M_PI / 2), "heading +0");
  EXPECT_EQ(heading_words(M_PI / 3, 0.0), "heading +60");
  EXPECT_EQ(heading_words(-M_PI / 6, 0.0), "heading -30");
  EXPECT_EQ(heading_words(-M_PI + 0.01, 0.0), "heading +180") << "behind is one word, not two";
}

TEST(TriggerAudit, ACommandsTargetOnAFrontierIsNamedByTheFrontier) {
  Frontier f;
  f.id = 7;
  f.waypoint = Eigen::Vector2d(2.5, -1.0);
  f.value = 0.4;
  DeliberatorCommand c;
  c.kind = CommandKind::PersistentTarget;
  c.target_x = 2.5;
  c.target_y = -1.0;
  TriggerOutcome on_frontier;
  describe_command(on_frontier, c, {f}, 0.0);
  EXPECT_EQ(on_frontier.model_choice, "frontier 7");
  EXPECT_DOUBLE_EQ(*on_frontier.model_value, 0.4);
  c.target_x = 3.0;
  TriggerOutcome elsewhere;
  describe_command(elsewhere, c, {f}, 0.0);
  EXPECT_EQ(elsewhere.model_choice, "target (3.00, -1.00)");
  c.kind = CommandKind::ChangeFloor;
  c.target_floor = 2;
  TriggerOutcome floor;
  describe_command(floor, c, {f}, 0.0);
  EXPECT_EQ(floor.model_choice, "floor 2");
}

TEST(TriggerAudit, OnlyThisStepsUnresolvedTriggersAreResolved) {
  TriggerAudit audit;
  TriggerOutcome old;
  old.kind = TriggerKind::DistantFrontier;
  old.step = 3;
  audit.add(old);
  TriggerOutcome stall = old;
  stall.kind = TriggerKind::ContactStall;
  stall.step = 9;
  audit.add(stall);
  TriggerOutcome floor = stall;
  floor.kind = TriggerKind::FloorStall;
  audit.add(floor);
  EXPECT_EQ(audit.unresolved(9, TriggerKind::DistantFrontier), nullptr) << "step 3's is not step 9's";
  TriggerOutcome* first = audit.unresolved(9, std::nullopt);
  ASSERT_NE(first, nullptr);
  EXPECT_EQ(first->kind, TriggerKind::ContactStall) << "in the order raised";
  first->resolution = TriggerResolution::Fallback;
  ASSERT_NE(audit.unresolved(9, std::nullopt), nullptr);
  EXPECT_EQ(audit.unresolved(9, std::nullopt)->kind, TriggerKind::FloorStall);
  EXPECT_EQ(audit.outcomes().size(), 3u);
}

}  // namespace
}  // namespace fsnav::reactive_base
