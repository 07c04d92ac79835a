#pragma once
// Where the robot is in the episode, as every part of the base reads it: the step being run,
// the pose it reported (the last finite one) and the camera of the last view it mapped.
// ReactiveBase owns the one instance and updates it; the parts hold it read-only.
#include <Eigen/Core>

#include "fsnav/reactive_base/types.hpp"

namespace fsnav::reactive_base {

struct RobotState {
  long step = -1;
  Pose3 pose;
  bool have_pose = false;  // false until the first finite pose
  // The camera of the last mapped view: what "in view" means for a goal instance.
  double view_hfov_rad = 1.38;
  double view_max_depth_m = 5.0;

  Eigen::Vector2d position() const { return {pose.x, pose.y}; }
};

}  // namespace fsnav::reactive_base
