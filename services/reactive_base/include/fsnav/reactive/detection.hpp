#pragma once
// Goal and context detections as world points: the box's depth pixels near its median depth.
#include <Eigen/Core>

#include <span>
#include <string>
#include <vector>

#include "fsnav/reactive/types.hpp"

namespace fsnav::reactive {

// Empty when the detection is usable with this camera; otherwise what is wrong with it.
std::string validate_detection(const DetectionInput& detection, const CameraModel& camera);

// Back-projected box pixels whose depth is within `band_m` of the box's median depth
// (the detection's own median when it carries one) and that lie at least `min_height_m`
// above the floor: a box also holds floor beside and in front of its object, at about the
// object's depth. Empty when the box has no such depth.
std::vector<Eigen::Vector3d> detection_points(const DetectionInput& detection, const CameraModel& camera,
                                              const Pose3& pose, std::span<const uint16_t> depth_mm,
                                              double band_m, double min_height_m);

}  // namespace fsnav::reactive
