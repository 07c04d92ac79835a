#pragma once
// Plain C++ inputs and outputs of the reactive base. They mirror the IDL messages
// (idl/fsnav.idl) without depending on DDS; main.cpp converts between the two.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace fsnav::reactive_base {

// Same order as fsnav_msg_ActionKind / StopReason / TriggerKind / ControlMode / CommandKind.
enum class ActionKind { Stop, MoveForward, TurnLeft, TurnRight, LookUp, LookDown };
enum class StopReason { None, GoalReached, NoFrontier };
enum class TriggerKind { ContactStall, NoDisplacement, DistantFrontier, FrontierExhaustion, FloorStall };
enum class ControlMode { Scan, Frontier, Goal, PersistentTarget, Recovery, Stairs, Deliberating, Stopped };
enum class CommandKind { None, PersistentTarget, EscapeMacro, DisableRegion, ChangeFloor };
enum class FrontierChoice { DeliberateFar, Argmax, DeliberateAll };
enum class GateOutcome { Accepted, Rejected, FailOpen };
// A gate verdict as the base keeps it: the outcome and the model's confidence in its answer.
// A verdict given without a confidence (tests, a replay) is a sure one.
struct GateAnswer {
  GateAnswer(GateOutcome outcome_in, double confidence_in = 1.0) : outcome(outcome_in), confidence(confidence_in) {}
  GateOutcome outcome;
  double confidence;
};
// Why a slow-layer decision ended in the base, in the order of the IDL's FallbackCause.
enum class FallbackCause { None, Declined, EmptyMemory, Outage, Unparsable, Budget, Watchdog, Breaker, NoSkill,
                           DeliberatorLost, Timeout, NoDeliberator };
inline constexpr size_t kFallbackCauseCount = static_cast<size_t>(FallbackCause::NoDeliberator) + 1;
// What became of a trigger: no slow layer waited for it, a command answered it, or the slow
// layer's decision ended in the base (a fallback, by cause).
enum class TriggerResolution { Unanswered, Command, Fallback };

const char* to_string(ActionKind kind);
const char* to_string(TriggerKind kind);
const char* to_string(ControlMode mode);
const char* to_string(TriggerResolution resolution);
const char* to_string(FallbackCause cause);  // the names of episodes.jsonl

struct Pose3 {
  double x = 0;
  double y = 0;
  double z = 0;
  double yaw = 0;
};

// Pinhole camera of the depth/RGB pair (planar depth along the optical axis).
struct CameraModel {
  int width = 0;
  int height = 0;
  double fx = 0;
  double fy = 0;
  double cx = 0;
  double cy = 0;
  double hfov_rad = 0;
  double min_depth_m = 0;
  double max_depth_m = 0;
  double height_m = 0;  // above the floor
  double tilt_rad = 0;  // positive looks up
};

struct BoxPx {
  int x0 = 0;
  int y0 = 0;
  int x1 = 0;
  int y1 = 0;
};

struct DetectionInput {
  std::string category;
  float score = 0;
  BoxPx box;
  float median_depth_m = 0;  // 0: unknown, computed from the depth image
  // The segmenter's mask over the box, run-length encoded as ObjectDetection.mask_runs in
  // idl/fsnav.idl (mask.hpp reads it); empty: no mask, the box's depth band stands in.
  std::vector<uint32_t> mask_runs = {};
};

struct RoomProbability {
  std::string room_type;
  float probability = 0;
};

// OnRequest: the observation left its image out; StepInput::rgb_source sends it when asked.
enum class RgbEncoding { Jpeg, Rgb8, OnRequest };

class RgbSource;  // rgb_source.hpp

// One step's observation and perception frame. Spans point into the caller's buffers.
struct StepInput {
  long step = 0;
  Pose3 pose;
  // The simulator's floor index (Observation.floor). The base never reads it: floors come from
  // the pose's z (floor_planes.hpp); main.cpp leaves it 0, tests set it wrong to show that.
  int floor = 0;
  uint64_t collisions = 0;  // cumulative
  CameraModel camera;
  RgbEncoding rgb_encoding = RgbEncoding::Jpeg;
  std::span<const uint8_t> rgb;  // empty with OnRequest
  RgbSource* rgb_source = nullptr;  // where an OnRequest image comes from; not owned
  std::span<const uint16_t> depth_mm;  // row-major, 0 = no return
  std::vector<DetectionInput> detections;
  float image_text_score = 0;
  std::vector<RoomProbability> room_probabilities;
};

struct EpisodeContext {
  std::string episode_id;
  std::string goal_category;
  FrontierChoice frontier_choice = FrontierChoice::DeliberateFar;
  bool rescan = true;
  long max_steps = 500;
};

// ---------------------------------------------------------------- outputs
struct FrontierSummary {
  uint32_t id = 0;
  double x = 0;
  double y = 0;
  float value = 0;
  float distance_m = 0;
  uint32_t discovery_keyframe_id = 0;
};

// A floor the base knows (issue 21): one it has been on, or one that a stair it saw or took
// leads to. A floor not visited yet has nothing explored and no frontiers; its record is the
// stair that leads there from the current floor (the entry point), when there is one here.
struct FloorSummary {
  int floor = 0;
  float explored_m2 = 0;
  uint32_t frontier_count = 0;
  bool exhausted = false;
  bool visited = true;
  bool has_entry = false;  // a known stair on the current floor leads there
  double entry_x = 0;      // that stair (the nearest), on the current floor
  double entry_y = 0;
  bool entry_leads_up = false;
  bool open = false;  // the base's floor rule would take a stair toward it now (StairController::open_floors)
};

struct TriggerEvent {
  TriggerKind kind = TriggerKind::ContactStall;
  long step = 0;
  Pose3 pose;
  int floor = 0;
  std::vector<FrontierSummary> frontiers;
  std::vector<FloorSummary> floors;
  std::vector<float> tried_headings_rad;
  uint32_t keyframe_id = 0;
};

// What became of one trigger, for the audit of the slow layer: the base's own answer to it
// (for a frontier choice the argmax frontier) against the command's, in the same words
// ("frontier 12", "heading +60", "floor 1", "no target"), so the two compare as strings.
struct TriggerOutcome {
  TriggerKind kind = TriggerKind::ContactStall;
  long step = 0;
  int floor = 0;
  Pose3 pose;
  std::string base_choice;
  std::optional<double> base_value;  // the argmax frontier's value
  TriggerResolution resolution = TriggerResolution::Unanswered;
  FallbackCause fallback = FallbackCause::None;
  std::string model_choice;  // empty unless a command
  std::optional<double> model_value;  // the chosen frontier's value
  uint64_t calls = 0;
  uint64_t image_calls = 0;
  double think_s = 0;
};

struct ObjectSighting {
  std::string category;
  double x = 0;
  double y = 0;
  double z = 0;
  float score = 0;
};

// The keyframe's depth, every `stride`-th pixel of the camera's (idl KeyframeDepth).
struct KeyframeDepthWrite {
  int width = 0;  // 0×0: none
  int height = 0;
  double fx = 0, fy = 0, cx = 0, cy = 0;  // at this resolution
  double camera_height_m = 0;
  double tilt_rad = 0;
  std::vector<uint16_t> depth_mm;  // row-major, 0 = no return
};

struct KeyframeWrite {
  uint32_t keyframe_id = 0;
  long step = 0;
  int floor = 0;
  Pose3 pose;
  float hfov_rad = 0;
  std::vector<uint8_t> jpeg;  // 160×120 thumbnail
  std::vector<ObjectSighting> visible_objects;
  KeyframeDepthWrite depth;
};

struct CellRef {
  int row = 0;
  int col = 0;
};

struct SemanticWrite {
  long step = 0;
  int floor = 0;
  Pose3 pose;
  uint32_t keyframe_id = 0;
  double grid_origin_x = 0;
  double grid_origin_y = 0;
  double grid_resolution_m = 0;
  std::vector<RoomProbability> room_probabilities;
  std::vector<CellRef> footprint;  // one occupancy cell per covered semantic-grid block
  std::vector<ObjectSighting> objects;
};

struct InstancePoint {
  float x = 0;
  float y = 0;
  float z = 0;
};

// The instance the base is about to fuse, as one detection shows it: the centroid of its mask
// points (the box's depth-band points without a mask) and those points, subsampled.
struct GateCandidate {
  uint32_t candidate_id = 0;
  DetectionInput detection;
  std::vector<uint8_t> crop_jpeg;
  double x = 0;
  double y = 0;
  double z = 0;
  int floor = 0;
  std::vector<InstancePoint> points;  // at most kGatePointsMax
};
inline constexpr size_t kGatePointsMax = 64;  // the IDL bound of GateRequest.instance_points

// What perceive() produces: everything to publish before the action is decided.
struct PerceptionOutput {
  std::vector<TriggerEvent> triggers;
  std::vector<KeyframeWrite> keyframes;
  std::vector<SemanticWrite> semantics;
  std::vector<GateCandidate> gate_requests;
  std::vector<std::string> input_errors;  // malformed parts of the input, each skipped
};

struct SlowLayerCounters {
  uint64_t calls = 0;
  uint64_t image_calls = 0;
  double think_s = 0;
  uint64_t gate_calls = 0;
  uint64_t gate_vetoes = 0;
  uint64_t gate_fail_open = 0;
  uint64_t floor_calls = 0;
  uint64_t rescans_fired = 0;
  uint64_t rescans_yielding = 0;
  uint64_t triggers = 0;
  uint64_t fallbacks = 0;
  std::array<uint64_t, kFallbackCauseCount> fallback_causes{};  // by FallbackCause; they sum to fallbacks
};

struct StepTraceOut {
  long step = 0;
  Pose3 pose;
  int floor = 0;
  ControlMode mode = ControlMode::Scan;
  double target_x = 0;
  double target_y = 0;
  ActionKind action = ActionKind::Stop;
  bool triggered = false;
  TriggerKind trigger = TriggerKind::ContactStall;
};

struct Decision {
  ActionKind action = ActionKind::Stop;
  StopReason stop_reason = StopReason::None;
  SlowLayerCounters counters;
  StepTraceOut trace;
};

// ---------------------------------------------------------------- external inputs
struct DeliberatorCommand {
  CommandKind kind = CommandKind::None;
  FallbackCause fallback = FallbackCause::None;  // anything but None: the loop ended in the reactive base
  double target_x = 0;
  double target_y = 0;
  int target_floor = 0;
  long validity_steps = 0;
  float heading_rad = 0;
  std::vector<ActionKind> macro;
  float region_radius_m = 0;
  uint64_t calls = 0;
  uint64_t image_calls = 0;
  double think_s = 0;
};

}  // namespace fsnav::reactive_base
