#pragma once
// Object map of one category on one floor: the back-projected points of every fused
// detection, clustered into instances by euclidean distance (PCL, in object_map.cpp only).
// An instance is confirmed once enough distinct detections support it, and once it was
// detected in a large enough share of the frames that showed it in a clear view.
#include <Eigen/Core>

#include <cstdint>
#include <functional>
#include <optional>
#include <unordered_map>
#include <vector>

#include "fsnav/reactive_base/config.hpp"

namespace fsnav::reactive_base {

struct ObjectInstance {
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  std::vector<Eigen::Vector2d> footprint;  // the instance's points on the floor plane
  int support = 0;                         // distinct detections among its points
  int views = 0;                           // frames that showed it clearly (most of any of its voxels)
  bool confirmed = false;
  float best_score = 0;
  // Where the robot stood when it saw the instance: of the places its points were first seen
  // from, the nearest to the instance. None when the detections came without one.
  std::optional<Eigen::Vector2d> seen_from;
  // Horizontal distance from (x, y) to the nearest point of the instance.
  double distance_to(double x, double y) const;
};

class ObjectMap {
 public:
  explicit ObjectMap(const ObjectConfig& config) : config_(config) {}

  // Fuses one detection's points (world frame, z above the floor), seen by a robot standing at
  // `seen_from` (when given), and re-clusters.
  void add_detection(const std::vector<Eigen::Vector3d>& points, float score,
                     std::optional<Eigen::Vector2d> seen_from = std::nullopt);
  // Counts a view for every voxel that `in_clear_view` says this frame shows, before the
  // frame's detections are fused. A real object within the detector's range is detected in
  // most such views; one detected in fewer than `min_detection_ratio` of them (a look-alike,
  // or a false detection that fell on it twice) is not confirmed.
  void count_views(const std::function<bool(const Eigen::Vector3d&)>& in_clear_view);
  const std::vector<ObjectInstance>& instances() const { return instances_; }
  // The mean point of each voxel of instance `index` (world frame, z above the floor).
  std::vector<Eigen::Vector3d> voxel_means(size_t index) const;
  // The confirmed instance nearest to (x, y), or nullptr.
  const ObjectInstance* nearest_confirmed(double x, double y) const;
  size_t point_count() const { return points_fused_; }
  // What clustering runs over: bounded by the objects' volume, not by how often they were seen.
  size_t voxel_count() const { return voxels_.size(); }

 private:
  // Fused points are kept per voxel (half the cluster tolerance): an object seen at every
  // step would otherwise pile up thousands of points in its volume, and clustering them
  // costs seconds per step (seen on gibson-train). A voxel keeps its first point (for the
  // footprint), the sum of its points (for the centroid) and the detections that hit it.
  struct Voxel {
    Eigen::Vector3d first;
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    size_t points = 0;
    std::vector<uint32_t> detections;  // ascending, distinct
    float best_score = 0;
    int views = 1;                     // the frame that made it showed it
    std::optional<Eigen::Vector2d> seen_from;  // the robot's position at the voxel's first point
  };
  void add_point(const Eigen::Vector3d& p, uint32_t detection, float score, const std::optional<Eigen::Vector2d>& seen_from);
  void recluster();
  std::optional<Eigen::Vector2d> nearest_viewpoint(const std::vector<size_t>& members, const Eigen::Vector2d& to) const;
  bool confirms(int support, int views) const;

  ObjectConfig config_;
  std::vector<Voxel> voxels_;
  std::unordered_map<int64_t, size_t> voxel_of_key_;
  std::vector<ObjectInstance> instances_;
  std::vector<std::vector<size_t>> voxels_of_instance_;  // parallel to instances_
  uint32_t detections_ = 0;
  size_t points_fused_ = 0;
};

}  // namespace fsnav::reactive_base
