#pragma once
// The goal detections' way through the verification gate. Without a gate every goal detection
// is fused (VLFM). With one, the GateLedger rules on each: fused or dropped on the verdict it
// kept, held while one is due, or sent as a request (an instance crop, its points), at most
// `gate.max_requests_per_step` per step. A request's points wait here until its verdict;
// those without one when the step decides are fused fail-open.
#include <Eigen/Core>

#include <cstdint>
#include <map>
#include <optional>
#include <vector>

#include "fsnav/common/image.hpp"
#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/floor_maps.hpp"
#include "fsnav/reactive_base/gate_ledger.hpp"
#include "fsnav/reactive_base/rgb_input.hpp"
#include "fsnav/reactive_base/robot_state.hpp"
#include "fsnav/reactive_base/types.hpp"

namespace fsnav::reactive_base {

class GateRequests {
 public:
  GateRequests(const GateConfig& config, const RobotState& robot, FloorMaps& maps, SlowLayerCounters& counters)
      : config_(config), robot_(robot), maps_(maps), counters_(counters), ledger_(config) {}

  void set_gate_present(bool present) { gate_present_ = present; }
  // Each frame's requests are capped (and crop the frame's one decoded image).
  void begin_frame();
  // A goal detection (`points`, their `centroid`) on the current floor: fused at once without a
  // gate, otherwise as the ledger rules; a request (its crop from `rgb`) goes into `out.gate_requests`.
  void goal_detection(const StepInput& input, StepRgb& rgb, const DetectionInput& d,
                      const std::vector<Eigen::Vector3d>& points, const Eigen::Vector3d& centroid, PerceptionOutput& out);
  // The gate's verdict on a request: fused unless rejected. A late or duplicate one is ignored.
  void resolve(uint32_t candidate_id, const GateAnswer& answer);
  // Every request still without a verdict is fused as VLFM would (fail-open).
  void fail_open_pending();

  uint64_t ungated_fusions() const { return ungated_fusions_; }
  uint64_t verdicts_reused() const { return verdicts_reused_; }
  const GateLedger& ledger() const { return ledger_; }
  GateLedger& ledger() { return ledger_; }  // the decision maker takes (or gives up) second looks

 private:
  struct PendingCandidate {
    std::vector<Eigen::Vector3d> points;
    float score;
    int floor;
  };
  // The request about `d` (its crop from this frame's image, its points subsampled).
  GateCandidate make_candidate(StepRgb& rgb, const DetectionInput& d, const std::vector<Eigen::Vector3d>& points,
                               const Eigen::Vector3d& centroid, PerceptionOutput& out);

  GateConfig config_;
  const RobotState& robot_;
  FloorMaps& maps_;
  SlowLayerCounters& counters_;
  bool gate_present_ = false;
  GateLedger ledger_;
  std::map<uint32_t, PendingCandidate> pending_;
  uint32_t next_candidate_ = 1;
  uint64_t verdicts_reused_ = 0;
  uint64_t ungated_fusions_ = 0;
  // This frame's: whether its image was asked for (a decode error is reported once), and the requests made.
  bool rgb_tried_ = false;
  int requests_ = 0;
};

}  // namespace fsnav::reactive_base
