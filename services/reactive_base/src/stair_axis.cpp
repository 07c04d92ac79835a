// fit_stair_axis: a least-squares plane through a seen stair's points.
#include "fsnav/reactive_base/stair_axis.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace fsnav::reactive_base {

namespace {

// Stairs people walk rise between about 20° (a long, shallow flight) and 45° (steep cellar
// stairs); building codes keep them inside 30–42°. Outside 15°–60° the points are not a flight
// of stairs (a landing, a railing, the stairwell's walls).
const double kMinSlope = std::tan(15.0 * M_PI / 180.0);
const double kMaxSlope = std::tan(60.0 * M_PI / 180.0);

}  // namespace

std::optional<StairAxis> fit_stair_axis(const std::vector<Eigen::Vector3d>& points, const StairAxisLimits& limits) {
  if (static_cast<int>(points.size()) < std::max(3, limits.min_points)) return std::nullopt;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  double z_min = INFINITY, z_max = -INFINITY, nearest_level = INFINITY;
  for (const Eigen::Vector3d& p : points) {
    mean += p;
    z_min = std::min(z_min, p.z());
    z_max = std::max(z_max, p.z());
    nearest_level = std::min(nearest_level, std::abs(p.z()));
  }
  mean /= static_cast<double>(points.size());
  if (z_max - z_min < limits.min_rise_m || nearest_level > limits.max_edge_gap_m) return std::nullopt;
  // Centred normal equations for z − z̄ = g·((x, y) − (x̄, ȳ)).
  Eigen::Matrix2d xx = Eigen::Matrix2d::Zero();
  Eigen::Vector2d xz = Eigen::Vector2d::Zero();
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector2d d = p.head<2>() - mean.head<2>();
    xx += d * d.transpose();
    xz += d * (p.z() - mean.z());
  }
  // Points along one line in x, y leave the plane's tilt across it undetermined.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> spread(xx);
  if (spread.eigenvalues().minCoeff() <= 1e-9 * std::max(1.0, spread.eigenvalues().maxCoeff())) return std::nullopt;
  const Eigen::Vector2d g = xx.ldlt().solve(xz);
  const double slope = g.norm();
  if (!std::isfinite(slope) || slope < kMinSlope || slope > kMaxSlope) return std::nullopt;
  double squared = 0;
  for (const Eigen::Vector3d& p : points) {
    const double r = p.z() - mean.z() - g.dot(p.head<2>() - mean.head<2>());
    squared += r * r;
  }
  if (std::sqrt(squared / static_cast<double>(points.size())) > limits.max_residual_m) return std::nullopt;
  StairAxis axis;
  axis.rise = g / slope;
  axis.slope = slope;
  // Along the axis from the centroid, z = z̄ + slope·s is 0 at s = −z̄ / slope.
  axis.edge = mean.head<2>() - (mean.z() / slope) * axis.rise;
  return axis;
}

}  // namespace fsnav::reactive_base
