// GateRequests: goal detections fused, dropped, held or asked about at the verification gate.
#include "fsnav/reactive_base/gate_requests.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

#include "fsnav/reactive_base/rgb_input.hpp"

namespace fsnav::reactive_base {

void GateRequests::begin_frame() {
  rgb_tried_ = false;
  requests_ = 0;
}

void GateRequests::goal_detection(const StepInput& input, StepRgb& rgb, const DetectionInput& d,
                                  const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& centroid,
                                  PerceptionOutput& out) {
  FloorState& here = maps_.here();
  if (!gate_present_) {
    here.goals.add_detection(points, d.score);  // VLFM: fuse every detection
    ++ungated_fusions_;
    return;
  }
  GateEvidence evidence = gate_evidence(points, d.box, input.camera, robot_.position());
  evidence.detector_score = d.score;
  const LedgerDecision decision = ledger_.rule(maps_.index(), evidence);
  switch (decision.ruling) {
    case GateRuling::Fuse:
      here.goals.add_detection(points, d.score);
      ++verdicts_reused_;
      return;
    case GateRuling::Drop: ++verdicts_reused_; return;
    case GateRuling::Wait: return;  // its verdict is due this step; later frames show it again
    case GateRuling::Ask: break;
  }
  if (requests_ >= config_.max_requests_per_step) return;  // proposed again by a later frame
  GateCandidate candidate = make_candidate(rgb, d, points, centroid, out);
  ledger_.asked(decision, candidate.candidate_id, maps_.index(), points, evidence);
  spdlog::debug("step {}: gate asked about candidate {} ({}) at ({:.2f}, {:.2f})", robot_.step, candidate.candidate_id,
                decision.why, candidate.x, candidate.y);
  pending_[candidate.candidate_id] = PendingCandidate{points, d.score, maps_.index()};
  ++counters_.gate_calls;
  ++requests_;
  out.gate_requests.push_back(std::move(candidate));
}

GateCandidate GateRequests::make_candidate(StepRgb& rgb, const DetectionInput& d,
                                           const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& centroid,
                                           PerceptionOutput& out) {
  const Image* image = rgb.image();
  if (!rgb_tried_ && !image && !rgb.error().empty()) out.input_errors.push_back(rgb.error());  // once a frame
  rgb_tried_ = true;
  GateCandidate candidate;
  candidate.candidate_id = next_candidate_++;
  candidate.detection = d;
  candidate.x = centroid.x();
  candidate.y = centroid.y();
  candidate.z = centroid.z();
  candidate.floor = maps_.index();
  const size_t stride = std::max<size_t>(1, (points.size() + kGatePointsMax - 1) / kGatePointsMax);
  for (size_t i = 0; i < points.size(); i += stride) {
    candidate.points.push_back(InstancePoint{static_cast<float>(points[i].x()), static_cast<float>(points[i].y()),
                                             static_cast<float>(points[i].z())});
  }
  if (image) {
    const int m = config_.crop_margin_px;
    candidate.crop_jpeg = rgb.encode(crop(*image, std::max(0, d.box.x0 - m), std::max(0, d.box.y0 - m),
                                          std::min(image->width, d.box.x1 + m), std::min(image->height, d.box.y1 + m)));
  }
  return candidate;
}

void GateRequests::resolve(uint32_t candidate_id, const GateAnswer& answer) {
  auto it = pending_.find(candidate_id);
  if (it == pending_.end()) return;  // a late or duplicate verdict
  ledger_.settle(candidate_id, answer);
  if (answer.outcome == GateOutcome::Rejected) {
    ++counters_.gate_vetoes;
  } else {
    if (answer.outcome == GateOutcome::FailOpen) ++counters_.gate_fail_open;
    // The floor it was seen on, though the robot may have left it since.
    if (FloorState* f = maps_.floor(it->second.floor)) f->goals.add_detection(it->second.points, it->second.score);
  }
  pending_.erase(it);
}

void GateRequests::fail_open_pending() {
  while (!pending_.empty()) resolve(pending_.begin()->first, GateAnswer(GateOutcome::FailOpen, 0.0));
}

}  // namespace fsnav::reactive_base
