#pragma once
// A seen stair's ascent: the plane z = a + g·(x, y) fitted to its points gives the direction it
// rises in (g) and the line where it meets the floor (z = 0). A stair is entered there, along
// its axis; heading for its points' centroid instead walks into its side when the robot comes
// at it from the side (docs/reactive_base.md, "Stairs").
#include <Eigen/Core>

#include <optional>
#include <vector>

namespace fsnav::reactive_base {

struct StairAxisLimits {
  int min_points = 8;            // voxels of the stair's points; fewer do not give a plane
  double max_residual_m = 0.25;  // RMS distance in z from the fitted ramp: more is not one ramp
  double min_rise_m = 0.3;       // z spread of the points: a ramp seen rises at least this much
  double max_edge_gap_m = 0.75;  // the point nearest the floor's level lies within this of it in z:
                                 // the edge is found near points, not extrapolated from far ones
};

struct StairAxis {
  Eigen::Vector2d edge = Eigen::Vector2d::Zero();  // where the fitted ramp meets the floor, on the line through the centroid
  Eigen::Vector2d rise = Eigen::Vector2d::UnitX();  // unit direction the ramp rises in
  double slope = 0;                                  // rise per metre along `rise`
};

// The ramp fitted to `points` (world x, y; z above the floor), or none when they do not make
// one: too few, too flat, too steep, too far from a plane, or all far above or below the floor
// (the edge would be a long extrapolation: a stair down seen by its lower flight, or the floor
// below through the opening).
std::optional<StairAxis> fit_stair_axis(const std::vector<Eigen::Vector3d>& points, const StairAxisLimits& limits);

}  // namespace fsnav::reactive_base
