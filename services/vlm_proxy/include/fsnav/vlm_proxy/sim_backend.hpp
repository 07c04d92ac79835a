#pragma once
// The simulated VLM (DESIGN.md §5): answers each typed task from the oracle's ground
// truth, as well as the evidence in the request allows, with configured accuracy,
// modelled latency and faults, and writes the same JSON text a real model returns.
#include <map>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "fsnav/common/config.hpp"
#include "fsnav/vlm_proxy/backend.hpp"
#include "fsnav/vlm_proxy/oracle.hpp"

namespace fsnav::vlm_proxy {

// Every field is in config/vlm_sim.yaml with the reason for its default.
struct SimSettings {
  uint64_t seed = 1;
  // Modelled latency: base + per image + uniform jitter in [-jitter, +jitter].
  double text_call_s = 2.5;
  double per_image_s = 0.6;
  double jitter_s = 0.4;
  bool sleep_modelled_latency = false;  // real-time mode: sleep the modelled latency
  // Faults, drawn per call in this order.
  double error_rate = 0.0;
  double timeout_rate = 0.0;
  double timeout_s = 60.0;  // modelled seconds a timed-out call costs
  double malformed_rate = 0.0;
  double fence_rate = 0.0;  // well-formed replies wrapped in ```json fences
  // Accuracy.
  double text_accuracy = 0.85;     // pick among goal-relevant descriptions
  double image_accuracy = 0.92;    // read one image that covers the region
  double dilution_per_image = 0.04;  // accuracy lost per extra image in one call
  double min_accuracy = 0.5;       // dilution never goes below chance
  double view_range_m = 5.0;       // an image shows a point within this range ...
  double view_hfov_deg = 79.0;     // ... inside this field of view, with nothing in between
  double verify_text_accuracy = 0.55;  // verify with no image to look at
  double rescan_false_alarm = 0.05;    // per call: claims a passage none of the views shows
  double oracle_timeout_s = 2.0;       // wall seconds to wait for sim_bridge
  // goal category → rooms and objects a description must mention to be goal-relevant.
  std::map<std::string, std::vector<std::string>> affinity;

  static SimSettings from_config(const Config& config);
};

class SimBackend final : public Backend {
 public:
  SimBackend(SimSettings settings, std::shared_ptr<Oracle> oracle);
  const std::string& name() const override { return name_; }
  BackendResult complete(const vlm::CompleteRequest& request, const CallContext& context) override;

  // Internals exposed for tests: the accuracy of one call carrying `images` images.
  double image_call_accuracy(int images) const;

 private:
  struct Answer;
  Answer answer(const vlm::CompleteRequest& request, std::mt19937_64& rng, const CallContext& context) const;
  Answer frontier_choice(const vlm::CompleteRequest& request, std::mt19937_64& rng, const CallContext& context) const;
  Answer verify(const vlm::CompleteRequest& request, std::mt19937_64& rng, const CallContext& context) const;
  Answer escape_heading(const vlm::CompleteRequest& request, std::mt19937_64& rng, const CallContext& context) const;
  Answer rescan(const vlm::CompleteRequest& request, std::mt19937_64& rng, const CallContext& context) const;
  Answer floor_change(const vlm::CompleteRequest& request, std::mt19937_64& rng, const CallContext& context) const;
  bool goal_relevant(const std::string& goal, const std::string& description) const;
  int floor_evidence(const std::string& goal, const std::string& summary) const;
  // Per candidate: whether some image of the request shows it (in field of view and range,
  // and in sight: the oracle casts the ray through the building).
  Expected<std::vector<bool>, std::string> candidates_shown(const vlm::CompleteRequest& request,
                                                            const CallContext& context) const;
  double half_fov() const;  // radians
  Expected<nlohmann::json, std::string> ask(OracleQuestion question, const vlm::CompleteRequest& request,
                                            const CallContext& context) const;

  std::string name_ = "sim";
  SimSettings settings_;
  std::shared_ptr<Oracle> oracle_;
};

}  // namespace fsnav::vlm_proxy
