// The one translation unit that includes PCL (it compiles slowly).
#include "fsnav/reactive/object_map.hpp"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/extract_clusters.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace fsnav::reactive {
namespace {
// Each detection contributes at most this many points, so re-clustering stays cheap.
constexpr size_t kPointsPerDetection = 16;
}  // namespace

double ObjectInstance::distance_to(double x, double y) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& p : footprint) best = std::min(best, std::hypot(p.x() - x, p.y() - y));
  return best;
}

void ObjectMap::add_detection(const std::vector<Eigen::Vector3d>& points, float score) {
  if (points.empty()) return;
  const uint32_t id = detections_++;
  const size_t step = std::max<size_t>(1, points.size() / kPointsPerDetection);
  for (size_t i = 0; i < points.size(); i += step) points_.push_back(TaggedPoint{points[i], id, score});
  recluster();
}

void ObjectMap::recluster() {
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points_.size());
  for (const TaggedPoint& t : points_) {
    cloud->push_back(pcl::PointXYZ(static_cast<float>(t.p.x()), static_cast<float>(t.p.y()),
                                   static_cast<float>(t.p.z())));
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
  for (const pcl::PointIndices& cluster : clusters) {
    ObjectInstance instance;
    std::set<uint32_t> supporting;
    for (int index : cluster.indices) {
      const TaggedPoint& t = points_[static_cast<size_t>(index)];
      instance.centroid += t.p;
      instance.footprint.emplace_back(t.p.x(), t.p.y());
      instance.best_score = std::max(instance.best_score, t.score);
      supporting.insert(t.detection);
    }
    instance.centroid /= static_cast<double>(cluster.indices.size());
    instance.support = static_cast<int>(supporting.size());
    instance.confirmed = instance.support >= config_.min_support;
    instances_.push_back(std::move(instance));
  }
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

}  // namespace fsnav::reactive
