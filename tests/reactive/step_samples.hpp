#pragma once
// What a test sends the base for one step, as the sim would: the observation (pose, camera,
// the synthetic world's depth) and its perception frame (no detections, a fixed image-text score).
#include <string>

#include "fsnav/common/dds/sample.hpp"
#include "fsnav/common/topics.hpp"
#include "synthetic_world.hpp"

namespace fsnav::reactive_base::testing {

inline dds::Sample<fsnav_msg_Observation> observation_of(const std::string& episode_id, int step, const Pose3& pose,
                                                         const CameraModel& cam, const SyntheticWorld& world) {
  dds::Sample<fsnav_msg_Observation> obs;
  dds::assign(obs->episode_id, episode_id);
  obs->step = step;
  obs->pose = fsnav_msg_OdomPose{pose.x, pose.y, 0, pose.yaw};
  obs->camera = fsnav_msg_CameraInfo{static_cast<uint16_t>(cam.width), static_cast<uint16_t>(cam.height),
                                     static_cast<float>(cam.fx),         static_cast<float>(cam.fy),
                                     static_cast<float>(cam.cx),         static_cast<float>(cam.cy),
                                     static_cast<float>(cam.hfov_rad),   0.5f,
                                     5.0f,                               0.88f,
                                     0.0f};
  dds::assign_sequence(obs->depth_mm, world.render_depth(cam, pose));
  return obs;
}

inline dds::Sample<fsnav_msg_PerceptionFrame> frame_of(const std::string& episode_id, int step) {
  dds::Sample<fsnav_msg_PerceptionFrame> frame;
  dds::assign(frame->episode_id, episode_id);
  frame->step = step;
  frame->image_text_score = 0.3f;
  return frame;
}

}  // namespace fsnav::reactive_base::testing
