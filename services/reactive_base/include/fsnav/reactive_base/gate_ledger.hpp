#pragma once
// The gate's verdicts, kept per instance. A detection of the goal is matched to the instance
// the gate was asked about (by its points); the gate is asked again only on new evidence:
// the robot came closer by a margin, sees the instance from another side, or the box shows a
// clearly different part of it. Otherwise an accepted instance's detections are fused and a
// rejected one's dropped without a call, so one object cannot spend the gate's cap.
//
// A veto the model was unsure of (confidence below `gate.second_look_below`) of a detection the
// detector was confident of (`second_look_min_score`) makes the instance due a second look. The
// robot walks up to an accepted instance and the gate is asked again on the way, but a vetoed
// one is never approached, so its first verdict was final. A second look is asked from
// `second_look_closer_m` nearer; its verdict stands.
#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/types.hpp"

namespace fsnav::reactive_base {

// What one detection shows of an instance, as the gate would judge it.
struct GateEvidence {
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // the detection's points' centroid
  double distance_m = 0;   // robot to that centroid
  double bearing_rad = 0;  // direction from the centroid to the robot: the side it is seen from
  double extent_m2 = 0;    // the box's area at that distance (px² × d² / (fx·fy)): how much is visible
  double detector_score = 1;  // the detection's score
};

// The evidence of a detection seen from `robot` with `camera`.
GateEvidence gate_evidence(const std::vector<Eigen::Vector3d>& points, const BoxPx& box, const CameraModel& camera,
                           const Eigen::Vector2d& robot);

enum class GateRuling {
  Ask,   // a new instance, or new evidence about a known one
  Fuse,  // accepted (or failed open) on the same evidence
  Drop,  // rejected on the same evidence
  Wait,  // a verdict on this instance is still outstanding
};

// An instance due a second look, as the robot would walk up to it.
struct SecondLook {
  int entry = -1;
  Eigen::Vector2d position = Eigen::Vector2d::Zero();  // the vetoed detection's centroid
  double vetoed_from_m = 0;                            // the robot's distance to it then
};

struct LedgerDecision {
  GateRuling ruling = GateRuling::Ask;
  int entry = -1;   // the matched instance, -1: none
  std::string why;  // for Ask: what is new ("new instance", "closer", "another side", "different box")
};

class GateLedger {
 public:
  explicit GateLedger(const GateConfig& config) : config_(config) {}

  // What to do with a detection of the goal on `floor`.
  LedgerDecision rule(int floor, const GateEvidence& evidence) const;
  // The gate was asked about it (after an Ask): the entry now waits for `candidate_id`.
  void asked(const LedgerDecision& decision, uint32_t candidate_id, int floor,
             const std::vector<Eigen::Vector3d>& points, const GateEvidence& evidence);
  // Records the verdict on `candidate_id`; false when no instance waits for it (late or duplicate).
  bool settle(uint32_t candidate_id, const GateAnswer& answer);
  size_t instances() const { return entries_.size(); }

  // The nearest instance on `floor` within `gate.second_look_within_m` of `robot` that is due a
  // second look, if any.
  std::optional<SecondLook> second_look_near(int floor, const Eigen::Vector2d& robot) const;
  // Whether `entry` is still due its second look (its verdict is not in yet).
  bool second_look_due(int entry) const;
  // The robot could not take the look (unreachable, not detected, too long): the veto stands.
  void give_up_second_look(int entry);

 private:
  // None: no second look is owed; Due: an unsure veto; Taken: asked again since (or given up).
  enum class SecondLookState { None, Due, Taken };
  struct Entry {
    int floor = 0;
    std::vector<Eigen::Vector2d> footprint;  // subsampled points of the detections asked about
    GateEvidence evidence;                   // what the latest request showed
    std::optional<GateOutcome> verdict;
    std::optional<uint32_t> pending;         // the outstanding request
    SecondLookState second_look = SecondLookState::None;
  };
  int match(int floor, const Eigen::Vector2d& position) const;
  std::string new_evidence(const Entry& entry, const GateEvidence& evidence) const;
  bool unsure(double confidence) const;

  GateConfig config_;
  std::vector<Entry> entries_;
};

}  // namespace fsnav::reactive_base
