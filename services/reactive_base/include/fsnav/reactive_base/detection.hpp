#pragma once
// Goal and context detections as world points: the mask's depth pixels when the detection
// carries a mask (the segmenter's), else the box's depth pixels near its median depth.
#include <Eigen/Core>

#include <span>
#include <string>
#include <vector>

#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/types.hpp"

namespace fsnav::reactive_base {

// Empty when the detection is usable with this camera; otherwise what is wrong with it
// (its box, score, depth, or its mask: see validate_mask).
std::string validate_detection(const DetectionInput& detection, const CameraModel& camera);

// The detection's object as back-projected points (world frame, z above the floor), only
// those at least `objects.min_point_height_m` above the floor:
//  - with a mask, VLFM's object cloud: the mask eroded by `objects.mask_erosion_px` (used
//    whole when that empties it), then the largest cluster of its points at
//    `objects.mask_cluster_m`. The mask says which pixels are the object; the erosion and the
//    cluster drop what its boundary error and its leaks let in of an occluder in front or of
//    the background behind;
//  - without (a segmenter-less deployment): the box's pixels within `objects.depth_band_m` of
//    the box's median depth (the detection's own median when it carries one). A box also
//    holds floor beside and in front of its object, and any occluder, at about its depth.
// Empty when no such depth is there.
std::vector<Eigen::Vector3d> detection_points(const DetectionInput& detection, const CameraModel& camera,
                                              const Pose3& pose, std::span<const uint16_t> depth_mm,
                                              const ObjectConfig& objects);

}  // namespace fsnav::reactive_base
