// GateRequests: without a gate every goal detection is fused; with one, a request per new
// instance (capped per step), kept verdicts settle later detections, and requests without a
// verdict are fused fail-open.
#include <gtest/gtest.h>

#include "fsnav/reactive_base/gate_requests.hpp"
#include "shipped_config.hpp"
#include "synthetic_world.hpp"

namespace fsnav::reactive_base {
namespace {

struct Gate {
  RobotState robot;
  SlowLayerCounters counters;
  FloorMaps maps{testing::shipped_config(), robot};
  GateRequests gate{testing::shipped_config().gate, robot, maps, counters};
  StepInput input;
  ImageBuffers images;
  PerceptionOutput out;

  Gate() {
    robot.pose = Pose3{0, 0, 0, 0};
    robot.have_pose = true;
    maps.update_floor(ActionKind::TurnLeft);
    input.camera = testing::test_camera();
  }
  // A chair detection with its points around (x, y).
  void detect(double x, double y) {
    DetectionInput d{"chair", 0.9f, BoxPx{60, 40, 100, 80}};
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < 8; ++i) points.emplace_back(x + 0.03 * (i % 4), y + 0.03 * (i / 4), 0.4);
    StepRgb rgb(input, images);
    gate.goal_detection(input, rgb, d, points, Eigen::Vector3d(x, y, 0.4), out);
  }
};

TEST(GateRequests, WithoutAGateEveryGoalDetectionIsFused) {
  Gate g;
  g.detect(2, 0);
  g.detect(2, 0);
  EXPECT_EQ(g.gate.ungated_fusions(), 2u);
  EXPECT_TRUE(g.out.gate_requests.empty());
  EXPECT_EQ(g.maps.here().goals.instances().size(), 1u);
}

TEST(GateRequests, ARejectedInstanceIsDroppedWithoutAnotherRequest) {
  Gate g;
  g.gate.set_gate_present(true);
  g.gate.begin_frame();
  g.detect(2, 0);
  g.detect(2, 0);  // its verdict is due: waits
  ASSERT_EQ(g.out.gate_requests.size(), 1u);
  EXPECT_EQ(g.counters.gate_calls, 1u);
  EXPECT_DOUBLE_EQ(g.out.gate_requests[0].x, 2.0);
  g.gate.resolve(g.out.gate_requests[0].candidate_id, GateOutcome::Rejected);
  g.gate.resolve(g.out.gate_requests[0].candidate_id, GateOutcome::Accepted);  // a duplicate: ignored
  EXPECT_EQ(g.counters.gate_vetoes, 1u);
  g.gate.begin_frame();
  g.detect(2, 0);
  EXPECT_EQ(g.out.gate_requests.size(), 1u) << "the same evidence asks no second time";
  EXPECT_EQ(g.gate.verdicts_reused(), 1u);
  EXPECT_TRUE(g.maps.here().goals.instances().empty()) << "nothing of a rejected instance is fused";
}

TEST(GateRequests, RequestsAreCappedPerStepAndUnansweredOnesFailOpen) {
  Gate g;
  g.gate.set_gate_present(true);
  g.gate.begin_frame();
  g.detect(2, 0);
  g.detect(2, 2);
  g.detect(2, -2);
  EXPECT_EQ(g.out.gate_requests.size(), static_cast<size_t>(testing::shipped_config().gate.max_requests_per_step));
  g.gate.fail_open_pending();
  EXPECT_EQ(g.counters.gate_fail_open, g.out.gate_requests.size());
  EXPECT_EQ(g.maps.here().goals.instances().size(), g.out.gate_requests.size());
}

}  // namespace
}  // namespace fsnav::reactive_base
