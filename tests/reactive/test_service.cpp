// The reactive_base process on its own DDS domain: it answers each lock-step with the action
// of that step, without waiting, when no gate and no deliberator are present.
#include <gtest/gtest.h>

#include <chrono>
#include <thread>

#include "fsnav/common/dds/reader.hpp"
#include "fsnav/common/dds/writer.hpp"
#include "fsnav/common/process.hpp"
#include "fsnav/common/topics.hpp"
#include "synthetic_world.hpp"

namespace fsnav {
namespace {

using namespace std::chrono_literals;
constexpr int kDomain = 110;

TEST(ReactiveService, AnswersEachStepWithItsAction) {
  ProcessSpec spec;
  spec.program = std::string(FSNAV_BIN_DIR) + "/reactive_base";
  spec.args = {"--domain", std::to_string(kDomain), "--config-dir", std::string(FSNAV_SOURCE_DIR) + "/config",
               "--log-level", "warn"};
  Process base(spec);

  dds::Participant participant(kDomain, "test_reactive_service");
  dds::Writer<fsnav_msg_EpisodeSpec> specs(participant, topics::kEpisodeSpec);
  dds::Writer<fsnav_msg_Observation> observations(participant, topics::kObservation);
  dds::Writer<fsnav_msg_PerceptionFrame> frames(participant, topics::kPerception);
  dds::Reader<fsnav_msg_Action> actions(participant, topics::kAction);
  ASSERT_TRUE(observations.wait_for_readers(1, 15s)) << "reactive_base never subscribed";
  ASSERT_TRUE(frames.wait_for_readers(1, 5s));
  ASSERT_TRUE(actions.wait_for_writers(1, 5s));

  dds::Sample<fsnav_msg_EpisodeSpec> episode;
  dds::assign(episode->episode_id, "svc:0");
  dds::assign(episode->goal_category, "chair");
  episode->max_steps = 500;
  episode->ablation.slow_layer = false;
  specs.write(episode);
  std::this_thread::sleep_for(200ms);  // the spec is state: let it arrive before step 0

  reactive::testing::SyntheticWorld world(8.0);
  const reactive::CameraModel cam = reactive::testing::test_camera();
  reactive::Pose3 pose{4, 4, 0, 0};
  uint64_t collisions = 0;
  for (int step = 0; step < 3; ++step) {
    const auto depth = world.render_depth(cam, pose);
    dds::Sample<fsnav_msg_Observation> obs;
    dds::assign(obs->episode_id, "svc:0");
    obs->step = step;
    obs->pose = fsnav_msg_Pose{pose.x, pose.y, 0, pose.yaw};
    obs->camera = fsnav_msg_CameraInfo{static_cast<uint16_t>(cam.width), static_cast<uint16_t>(cam.height),
                                       static_cast<float>(cam.fx), static_cast<float>(cam.fy),
                                       static_cast<float>(cam.cx), static_cast<float>(cam.cy),
                                       static_cast<float>(cam.hfov_rad), 0.5f, 5.0f, 0.88f, 0.0f};
    dds::assign_sequence(obs->depth_mm, depth);
    dds::Sample<fsnav_msg_PerceptionFrame> frame;
    dds::assign(frame->episode_id, "svc:0");
    frame->step = step;
    frame->image_text_score = 0.3f;
    observations.write(obs);
    frames.write(frame);

    std::optional<dds::Sample<fsnav_msg_Action>> answer;
    const auto until = std::chrono::steady_clock::now() + 10s;
    while (!answer && std::chrono::steady_clock::now() < until) {
      actions.wait(100ms);
      for (auto& a : actions.take_all()) {
        if (a.data->step == step) answer = std::move(a.data);
      }
    }
    ASSERT_TRUE(answer) << "no action for step " << step;
    EXPECT_STREQ((*answer)->episode_id, "svc:0");
    EXPECT_EQ((*answer)->kind, fsnav_msg_ACTION_TURN_LEFT);  // the initial scan
    EXPECT_EQ((*answer)->stop_reason, fsnav_msg_STOP_NONE);
    world.apply(reactive::ActionKind::TurnLeft, pose, collisions);
  }
  EXPECT_EQ(base.stop(), 0);
}

}  // namespace
}  // namespace fsnav
