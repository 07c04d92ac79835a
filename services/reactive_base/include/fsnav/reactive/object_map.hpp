#pragma once
// Object map of one category on one floor: the back-projected points of every fused
// detection, clustered into instances by euclidean distance (PCL, in object_map.cpp only).
// An instance is confirmed once enough distinct detections support it.
#include <Eigen/Core>

#include <cstdint>
#include <vector>

#include "fsnav/reactive/config.hpp"

namespace fsnav::reactive {

struct ObjectInstance {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector2d> footprint;  // the instance's points on the floor plane
  int support = 0;                         // distinct detections among its points
  bool confirmed = false;
  float best_score = 0;
  // Horizontal distance from (x, y) to the nearest point of the instance.
  double distance_to(double x, double y) const;
};

class ObjectMap {
 public:
  explicit ObjectMap(const ObjectConfig& config) : config_(config) {}

  // Fuses one detection's points (world frame, z above the floor) and re-clusters.
  void add_detection(const std::vector<Eigen::Vector3d>& points, float score);
  const std::vector<ObjectInstance>& instances() const { return instances_; }
  // The confirmed instance nearest to (x, y), or nullptr.
  const ObjectInstance* nearest_confirmed(double x, double y) const;
  size_t point_count() const { return points_.size(); }

 private:
  struct TaggedPoint {
    Eigen::Vector3d p;
    uint32_t detection;
    float score;
  };
  void recluster();

  ObjectConfig config_;
  std::vector<TaggedPoint> points_;
  std::vector<ObjectInstance> instances_;
  uint32_t detections_ = 0;
};

}  // namespace fsnav::reactive
