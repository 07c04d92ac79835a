#pragma once
// A detection of a small object as the gate ledger sees it, for the ledger's tests.
#include <Eigen/Core>

#include <vector>

#include "fsnav/reactive_base/gate_ledger.hpp"
#include "synthetic_world.hpp"

namespace fsnav::reactive_base::testing {

struct Sighting {
  std::vector<Eigen::Vector3d> points;
  GateEvidence evidence;
};

// A small object at (x, y) seen from `robot` with a box of `box_px` × `box_px` pixels, which
// the detector scored `detector_score`.
inline Sighting sighting(double x, double y, Eigen::Vector2d robot, int box_px = 40, double detector_score = 0.8) {
  Sighting s;
  for (int i = 0; i < 8; ++i) s.points.emplace_back(x + 0.03 * (i % 4), y + 0.03 * (i / 4), 0.4);
  s.evidence = gate_evidence(s.points, BoxPx{0, 0, box_px, box_px}, test_camera(), robot);
  s.evidence.detector_score = detector_score;
  return s;
}

}  // namespace fsnav::reactive_base::testing
