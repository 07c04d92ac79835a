#pragma once
// Simulated perception models (DESIGN.md §5) computed from the renderer's ground truth:
// an open-vocabulary detector with distance/area-dependent misses, false positives and
// confusions; a goal-conditioned image–text score; a noisy room classifier; and the
// compute model (per-model latency and GPU memory on the configured card).
#include <map>
#include <string>
#include <vector>

#include "fsnav/building/building.hpp"
#include "fsnav/common/config.hpp"
#include "fsnav/sim_bridge/renderer.hpp"
#include "fsnav/sim_bridge/rng.hpp"
#include "fsnav/sim_bridge/segmenter.hpp"

namespace fsnav::sim_bridge {

// When a visible instance is missed: by its median distance and its share of the image.
struct MissModel {
  double miss_base = 0.1;            // at ≤ 1 m with an instance of reference area
  double miss_per_metre = 0.08;      // added per metre beyond 1 m
  double miss_per_halving = 0.1;     // added per halving of pixel area below the reference
  double reference_area_fraction = 0.02;
  double miss_max = 0.95;
  int min_pixels = 30;               // fewer visible pixels: never detected
  double max_range_m = 5.0;
  double true_score_mean = 0.72, true_score_sd = 0.1;

  double miss_probability(double distance_m, double area_fraction) const;
};

// The object categories.
struct DetectorParams : MissModel {
  double false_positives_per_frame = 0.05;
  double false_positive_goal_share = 0.3;  // FPs of the (prompted) goal category
  double false_score_mean = 0.45, false_score_sd = 0.1;
  double confusion_probability = 0.15;     // a detection of a confusable class reports its partner
  std::map<std::string, std::string> confusion_partner;  // symmetric
};

// The `stairs` class (stair ramps; the reactive base changes floors on these detections).
struct StairDetectorParams : MissModel {};

struct ImageTextParams {
  double base = 0.12;
  double goal_weight = 0.55;
  double goal_saturation_fraction = 0.05;  // goal pixels (fraction of the image) at which that term is full
  double cooccurrence_weight = 0.18;
  double room_weight = 0.15;
  double noise_sd = 0.03;
};

struct RoomClassifierParams {
  double accuracy = 0.75;
  double top_probability_min = 0.45, top_probability_max = 0.9;
};

struct ModelCost {
  std::string name;
  std::string role;
  double latency_ms = 0;
  double memory_gb = 0;
};

struct ComputeParams {
  std::string gpu = "RTX 3090";
  double gpu_memory_gb = 24;
  std::vector<ModelCost> models;
  double frame_ms() const;
  double memory_gb() const;
};

struct PerceptionParams {
  DetectorParams detector;
  StairDetectorParams stairs;
  ImageTextParams image_text;
  RoomClassifierParams rooms;
  ComputeParams compute;
  SegmenterParams segmenter;
};

// Reads config/perception.yaml; throws ConfigError naming key, value and what is allowed,
// also when the models do not fit the card (the message lists every model and its memory).
PerceptionParams load_perception_params(const Config& config);

inline constexpr const char* kStairsCategory = "stairs";

// One instance seen in a frame.
struct VisibleInstance {
  int object = 0;  // index into Building::objects (visible_stairs: into Building::stairs)
  int pixels = 0;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;  // inclusive pixel box
  float median_depth_m = 0;
};
// The objects and the stair ramps (by stair index) seen in a frame, from one pass over it.
struct VisibleSet {
  std::vector<VisibleInstance> objects;
  std::vector<VisibleInstance> stairs;
};
VisibleSet visible_in(const Frame& frame);
std::vector<VisibleInstance> visible_instances(const Frame& frame);
// The stair ramps seen in a frame, by stair index.
std::vector<VisibleInstance> visible_stairs(const Frame& frame);

struct SimDetection {
  std::string category;
  float score = 0;
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  float median_depth_m = 0;
  int object = -1;  // ground truth: the instance, -1 for a false positive or stairs
  int stair = -1;   // ground truth of a `stairs` detection: the index into Building::stairs
  std::vector<uint32_t> mask_runs = {};  // the segmenter's mask over the box (ObjectDetection.mask_runs); empty: none
};

struct PerceptionOutput {
  std::vector<SimDetection> detections;  // by descending score, at most 64
  float image_text_score = 0;
  std::vector<std::pair<std::string, float>> room_probabilities;  // empty without room labels
  std::string true_room;
  float compute_ms = 0;
  std::vector<VisibleInstance> visible;  // ground truth: the objects in view (for scoring, not published)
};

class Perception {
 public:
  explicit Perception(PerceptionParams params);

  double miss_probability(double distance_m, double area_fraction) const;
  // Objects, then stairs (`stairs` boxes from the stairs miss model), then false positives.
  std::vector<SimDetection> detect(const std::vector<VisibleInstance>& visible, const building::Building& building,
                                   const Frame& frame, const std::string& goal, Rng& rng,
                                   const std::vector<VisibleInstance>& stairs = {}) const;
  float image_text_score(const std::vector<VisibleInstance>& visible, const building::Building& building, const Frame& frame,
                         const std::string& room, const std::string& goal, Rng& rng) const;
  std::vector<std::pair<std::string, float>> classify_room(const std::string& true_room, Rng& rng) const;
  // The room most floor pixels of the view lie in ("none" when unlabelled).
  static std::string room_in_view(const Frame& frame, const building::Floor& floor, const AgentState& agent);

  // All models on one frame. The segmenter draws from `mask_rng`, its own stream, so that
  // the detector, image-text and room draws are those of a stack without a segmenter.
  PerceptionOutput run(const Frame& frame, const building::Building& building, const AgentState& agent, const std::string& goal,
                       Rng& rng, Rng& mask_rng) const;
  const PerceptionParams& params() const { return params_; }

 private:
  PerceptionParams params_;
  Segmenter segmenter_;
  std::vector<std::string> vocabulary_;
};

}  // namespace fsnav::sim_bridge
