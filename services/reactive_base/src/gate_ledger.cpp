#include "fsnav/reactive_base/gate_ledger.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fsnav/reactive_base/view_scan.hpp"

namespace fsnav::reactive_base {
namespace {
// Footprint points kept per request and per instance: enough to match a sofa seen from its end.
constexpr size_t kFootprintPerRequest = 16;
constexpr size_t kFootprintMax = 256;
}  // namespace

GateEvidence gate_evidence(const std::vector<Eigen::Vector3d>& points, const BoxPx& box, const CameraModel& camera,
                           const Eigen::Vector2d& robot) {
  GateEvidence e;
  for (const auto& p : points) e.position += p.head<2>();
  if (!points.empty()) e.position /= static_cast<double>(points.size());
  const Eigen::Vector2d to_robot = robot - e.position;
  e.distance_m = to_robot.norm();
  e.bearing_rad = std::atan2(to_robot.y(), to_robot.x());
  const double pixels = static_cast<double>(box.x1 - box.x0) * static_cast<double>(box.y1 - box.y0);
  e.extent_m2 = pixels * e.distance_m * e.distance_m / std::max(1e-9, camera.fx * camera.fy);
  return e;
}

int GateLedger::match(int floor, const Eigen::Vector2d& position) const {
  int best = -1;
  double best_distance = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < entries_.size(); ++i) {
    if (entries_[i].floor != floor) continue;
    for (const Eigen::Vector2d& p : entries_[i].footprint) {
      const double d = (p - position).norm();
      if (d <= config_.same_instance_radius_m && d < best_distance) {
        best_distance = d;
        best = static_cast<int>(i);
      }
    }
  }
  return best;
}

std::string GateLedger::new_evidence(const Entry& entry, const GateEvidence& e) const {
  const GateEvidence& then = entry.evidence;
  if (entry.second_look == SecondLookState::Due && e.distance_m <= then.distance_m - config_.second_look_closer_m) {
    return "second look";
  }
  if (e.distance_m <= then.distance_m - config_.reask_closer_m) return "closer";
  if (std::abs(wrap_angle(e.bearing_rad - then.bearing_rad)) >= config_.reask_bearing_rad) return "another side";
  const double larger = std::max(e.extent_m2, then.extent_m2), smaller = std::min(e.extent_m2, then.extent_m2);
  if (larger >= config_.reask_extent_ratio * smaller) return "different box";
  return {};
}

LedgerDecision GateLedger::rule(int floor, const GateEvidence& evidence) const {
  const int index = match(floor, evidence.position);
  if (index < 0) return {GateRuling::Ask, -1, "new instance"};
  const Entry& entry = entries_[static_cast<size_t>(index)];
  if (entry.pending) return {GateRuling::Wait, index, {}};
  if (std::string why = new_evidence(entry, evidence); !why.empty()) return {GateRuling::Ask, index, std::move(why)};
  const bool rejected = entry.verdict == GateOutcome::Rejected;
  return {rejected ? GateRuling::Drop : GateRuling::Fuse, index, {}};
}

void GateLedger::asked(const LedgerDecision& decision, uint32_t candidate_id, int floor,
                       const std::vector<Eigen::Vector3d>& points, const GateEvidence& evidence) {
  if (decision.entry < 0 || static_cast<size_t>(decision.entry) >= entries_.size()) {
    entries_.push_back(Entry{floor, {}, evidence, std::nullopt, std::nullopt});
  }
  Entry& entry = decision.entry < 0 ? entries_.back() : entries_[static_cast<size_t>(decision.entry)];
  entry.evidence = evidence;
  entry.pending = candidate_id;
  const size_t step = std::max<size_t>(1, points.size() / kFootprintPerRequest);
  for (size_t i = 0; i < points.size() && entry.footprint.size() < kFootprintMax; i += step) {
    entry.footprint.emplace_back(points[i].head<2>());
  }
  if (entry.footprint.empty()) entry.footprint.push_back(evidence.position);
}

bool GateLedger::settle(uint32_t candidate_id, const GateAnswer& answer) {
  for (Entry& entry : entries_) {
    if (entry.pending != candidate_id) continue;
    entry.pending.reset();
    entry.verdict = answer.outcome;
    // Any verdict after an unsure veto was its second look; only the first unsure veto owes one.
    if (entry.second_look == SecondLookState::Due) {
      entry.second_look = SecondLookState::Taken;
    } else if (entry.second_look == SecondLookState::None && answer.outcome == GateOutcome::Rejected &&
               unsure(answer.confidence) && entry.evidence.detector_score >= config_.second_look_min_score) {
      entry.second_look = SecondLookState::Due;
    }
    return true;
  }
  return false;
}

// A confidence that is no probability (NaN, negative: a malformed reply) is no doubt: the veto stands.
bool GateLedger::unsure(double confidence) const {
  return confidence >= 0.0 && confidence < config_.second_look_below;
}

std::optional<SecondLook> GateLedger::second_look_near(int floor, const Eigen::Vector2d& robot) const {
  std::optional<SecondLook> nearest;
  double nearest_m = config_.second_look_within_m;
  for (size_t i = 0; i < entries_.size(); ++i) {
    const Entry& entry = entries_[i];
    if (entry.floor != floor || entry.second_look != SecondLookState::Due || entry.pending) continue;
    const double d = (entry.evidence.position - robot).norm();
    if (d > nearest_m) continue;
    nearest_m = d;
    nearest = SecondLook{static_cast<int>(i), entry.evidence.position, entry.evidence.distance_m};
  }
  return nearest;
}

bool GateLedger::second_look_due(int entry) const {
  return entry >= 0 && static_cast<size_t>(entry) < entries_.size() &&
         entries_[static_cast<size_t>(entry)].second_look == SecondLookState::Due;
}

void GateLedger::give_up_second_look(int entry) {
  if (second_look_due(entry)) entries_[static_cast<size_t>(entry)].second_look = SecondLookState::Taken;
}

}  // namespace fsnav::reactive_base
