// The one translation unit that includes PCL (it compiles slowly).
#include "fsnav/reactive_base/object_map.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace fsnav::reactive_base {
namespace {
// Each detection contributes at most this many points, so re-clustering stays cheap.
constexpr size_t kPointsPerDetection = 16;
}  // namespace

double ObjectInstance::distance_to(double x, double y) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& p : footprint) best = std::min(best, std::hypot(p.x() - x, p.y() - y));
  return best;
}

void ObjectMap::add_detection(const std::vector<Eigen::Vector3d>& points, float score,
                              std::optional<Eigen::Vector2d> seen_from) {
  if (points.empty()) return;
  const uint32_t id = detections_++;
  const size_t step = std::max<size_t>(1, points.size() / kPointsPerDetection);
  for (size_t i = 0; i < points.size(); i += step) add_point(points[i], id, score, seen_from);
  recluster();
}

void ObjectMap::add_point(const Eigen::Vector3d& p, uint32_t detection, float score,
                          const std::optional<Eigen::Vector2d>& seen_from) {
  const double size = config_.cluster_tolerance_m / 2;
  const auto cell = [&](double v) { return static_cast<int64_t>(std::floor(v / size)) & 0x1fffff; };
  const int64_t key = (cell(p.x()) << 42) | (cell(p.y()) << 21) | cell(p.z());
  auto [it, added] = voxel_of_key_.try_emplace(key, voxels_.size());
  if (added) {
    voxels_.push_back(Voxel{p});
    voxels_.back().seen_from = seen_from;
  }
  Voxel& v = voxels_[it->second];
  v.sum += p;
  ++v.points;
  if (v.detections.empty() || v.detections.back() != detection) v.detections.push_back(detection);
  v.best_score = std::max(v.best_score, score);
  ++points_fused_;
}

void ObjectMap::count_views(const std::function<bool(const Eigen::Vector3d&)>& in_clear_view) {
  for (Voxel& v : voxels_)
    if (in_clear_view(v.sum / static_cast<double>(v.points))) ++v.views;
  for (size_t i = 0; i < instances_.size(); ++i) {
    ObjectInstance& instance = instances_[i];
    for (size_t index : voxels_of_instance_[i]) instance.views = std::max(instance.views, voxels_[index].views);
    instance.confirmed = confirms(instance.support, instance.views);
  }
}

bool ObjectMap::confirms(int support, int views) const {
  return support >= config_.min_support && support >= config_.min_detection_ratio * views;
}

std::vector<Eigen::Vector3d> ObjectMap::voxel_means(size_t index) const {
  std::vector<Eigen::Vector3d> out;
  for (size_t v : voxels_of_instance_.at(index)) out.push_back(voxels_[v].sum / static_cast<double>(voxels_[v].points));
  return out;
}

void ObjectMap::recluster() {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(voxels_.size());
  for (const Voxel& v : voxels_) {
    const Eigen::Vector3d mean = v.sum / static_cast<double>(v.points);
    cloud->push_back(pcl::PointXYZ(static_cast<float>(mean.x()), static_cast<float>(mean.y()),
                                   static_cast<float>(mean.z())));
  }
  pcl::search::KdTree<pcl::PointXYZ>::Ptr tree(new pcl::search::KdTree<pcl::PointXYZ>);
  tree->setInputCloud(cloud);
  std::vector<pcl::PointIndices> clusters;
  pcl::EuclideanClusterExtraction<pcl::PointXYZ> extraction;
  extraction.setClusterTolerance(config_.cluster_tolerance_m);
  extraction.setMinClusterSize(1);
  extraction.setMaxClusterSize(std::numeric_limits<int>::max());
  extraction.setSearchMethod(tree);
  extraction.setInputCloud(cloud);
  extraction.extract(clusters);

  instances_.clear();
  voxels_of_instance_.clear();
  for (const pcl::PointIndices& cluster : clusters) {
    ObjectInstance instance;
    std::set<uint32_t> supporting;
    size_t points = 0;
    std::vector<size_t> members;
    for (int index : cluster.indices) {
      const Voxel& v = voxels_[static_cast<size_t>(index)];
      members.push_back(static_cast<size_t>(index));
      instance.views = std::max(instance.views, v.views);
      instance.centroid += v.sum;
      points += v.points;
      instance.footprint.emplace_back(v.first.x(), v.first.y());
      instance.best_score = std::max(instance.best_score, v.best_score);
      supporting.insert(v.detections.begin(), v.detections.end());
    }
    instance.centroid /= static_cast<double>(points);
    instance.seen_from = nearest_viewpoint(members, instance.centroid.head<2>());
    instance.support = static_cast<int>(supporting.size());
    instance.confirmed = confirms(instance.support, instance.views);
    instances_.push_back(std::move(instance));
    voxels_of_instance_.push_back(std::move(members));
  }
}

std::optional<Eigen::Vector2d> ObjectMap::nearest_viewpoint(const std::vector<size_t>& members,
                                                            const Eigen::Vector2d& to) const {
  std::optional<Eigen::Vector2d> best;
  for (size_t index : members) {
    const auto& from = voxels_[index].seen_from;
    if (from && (!best || (*from - to).norm() < (*best - to).norm())) best = from;
  }
  return best;
}

const ObjectInstance* ObjectMap::nearest_confirmed(double x, double y) const {
  const ObjectInstance* best = nullptr;
  double best_distance = std::numeric_limits<double>::infinity();
  for (const ObjectInstance& instance : instances_) {
    if (!instance.confirmed) continue;
    const double d = instance.distance_to(x, y);
    if (d < best_distance) {
      best_distance = d;
      best = &instance;
    }
  }
  return best;
}

}  // namespace fsnav::reactive_base
