#include "messages.hpp"

#include <algorithm>
#include <type_traits>

#include "fsnav/common/fallback_causes.hpp"
#include "fsnav/reactive_base/mask.hpp"

namespace fsnav::reactive_base {
namespace {

// The library's enums follow the IDL's order; these checks keep it that way.
static_assert(static_cast<int>(ActionKind::Stop) == fsnav_msg_ACTION_STOP);
static_assert(static_cast<int>(ActionKind::LookDown) == fsnav_msg_ACTION_LOOK_DOWN);
static_assert(static_cast<int>(StopReason::NoFrontier) == fsnav_msg_STOP_NO_FRONTIER);
static_assert(static_cast<int>(TriggerKind::FloorStall) == fsnav_msg_TRIGGER_FLOOR_STALL);
static_assert(static_cast<int>(ControlMode::Stopped) == fsnav_msg_MODE_STOPPED);
static_assert(static_cast<int>(CommandKind::ChangeFloor) == fsnav_msg_COMMAND_CHANGE_FLOOR);
static_assert(static_cast<int>(FrontierChoice::DeliberateAll) == fsnav_msg_FRONTIER_DELIBERATE_ALL);
static_assert(static_cast<int>(FallbackCause::NoDeliberator) == fsnav_msg_FALLBACK_NO_DELIBERATOR);
static_assert(std::is_same_v<decltype(SlowLayerCounters::fallback_causes), msg::FallbackTally>);

fsnav_msg_OdomPose to_msg(const Pose3& p) { return fsnav_msg_OdomPose{p.x, p.y, p.z, p.yaw}; }

void fill_sighting(fsnav_msg_ObjectSighting& out, const ObjectSighting& s) {
  dds::assign(out.category, s.category);
  out.x = s.x;
  out.y = s.y;
  out.z = s.z;
  out.score = s.score;
}

template <class Seq>
void fill_sightings(Seq& seq, const std::vector<ObjectSighting>& sightings) {
  const size_t n = std::min<size_t>(sightings.size(), 64);  // the IDL bound
  dds::resize_sequence(seq, n);
  for (size_t i = 0; i < n; ++i) fill_sighting(seq._buffer[i], sightings[i]);
}

GateOutcome to_outcome(fsnav_msg_GateVerdict verdict) {
  switch (verdict) {
    case fsnav_msg_GATE_ACCEPT: return GateOutcome::Accepted;
    case fsnav_msg_GATE_REJECT: return GateOutcome::Rejected;
    case fsnav_msg_GATE_ACCEPT_FAIL_OPEN: return GateOutcome::FailOpen;
  }
  return GateOutcome::FailOpen;
}

}  // namespace

EpisodeContext to_context(const fsnav_msg_EpisodeSpec& spec) {
  EpisodeContext c;
  c.episode_id = spec.episode_id;
  c.goal_category = spec.goal_category;
  c.frontier_choice = static_cast<FrontierChoice>(spec.ablation.frontier_choice);
  c.rescan = spec.ablation.rescan;
  c.max_steps = spec.max_steps;
  return c;
}

RgbEncoding to_rgb_encoding(fsnav_msg_ImageEncoding encoding) {
  switch (encoding) {
    case fsnav_msg_IMAGE_RGB8: return RgbEncoding::Rgb8;
    case fsnav_msg_IMAGE_ON_REQUEST: return RgbEncoding::OnRequest;
    default: return RgbEncoding::Jpeg;  // an unknown value is tried as JPEG, and its decode says what is wrong
  }
}

StepInput to_input(const fsnav_msg_Observation& obs, const fsnav_msg_PerceptionFrame& frame) {
  StepInput in;
  in.step = obs.step;
  in.pose = Pose3{obs.pose.x, obs.pose.y, obs.pose.z, obs.pose.yaw};
  // obs.floor is not read: the simulator's index is for scoring and logs; the base infers floors from z.
  in.collisions = obs.collisions;
  const fsnav_msg_CameraInfo& c = obs.camera;
  in.camera = CameraModel{c.width, c.height, c.fx, c.fy, c.cx, c.cy, c.hfov_rad, c.min_depth_m, c.max_depth_m,
                          c.height_m, c.tilt_rad};
  in.rgb_encoding = to_rgb_encoding(obs.rgb_encoding);
  in.rgb = std::span<const uint8_t>(obs.rgb._buffer, obs.rgb._length);
  in.depth_mm = std::span<const uint16_t>(obs.depth_mm._buffer, obs.depth_mm._length);
  for (const auto& d : dds::items(frame.detections)) {
    in.detections.push_back(DetectionInput{d.category, d.score, BoxPx{d.box.x0, d.box.y0, d.box.x1, d.box.y1},
                                           d.median_depth_m,
                                           std::vector<uint32_t>(d.mask_runs._buffer,
                                                                 d.mask_runs._buffer + d.mask_runs._length)});
  }
  in.image_text_score = frame.image_text_score;
  for (const auto& r : dds::items(frame.room_probabilities)) {
    in.room_probabilities.push_back(RoomProbability{r.room_type, r.probability});
  }
  return in;
}

DeliberatorCommand to_command(const fsnav_msg_Command& command) {
  DeliberatorCommand c;
  c.kind = static_cast<CommandKind>(command.kind);
  // A cause this base does not know (a newer deliberator) still ends in the base: counted as declined.
  c.fallback = static_cast<size_t>(command.fallback) < kFallbackCauseCount ? static_cast<FallbackCause>(command.fallback)
                                                           : FallbackCause::Declined;
  c.target_x = command.target_x;
  c.target_y = command.target_y;
  c.target_floor = command.target_floor;
  c.validity_steps = command.validity_steps;
  c.heading_rad = command.heading_rad;
  for (const auto& a : dds::items(command.macro)) c.macro.push_back(static_cast<ActionKind>(a));
  c.region_radius_m = command.region_radius_m;
  c.calls = command.calls;
  c.image_calls = command.image_calls;
  c.think_s = command.think_s;
  return c;
}

GateAnswer to_answer(const fsnav_msg_GateReply& reply) {
  return GateAnswer(to_outcome(reply.verdict), reply.confidence);  // the ledger judges the confidence
}

void fill_action(fsnav_msg_Action& out, const std::string& episode_id, long step, const Decision& d) {
  dds::assign(out.episode_id, episode_id);
  out.step = static_cast<int32_t>(step);
  out.kind = static_cast<fsnav_msg_ActionKind>(d.action);
  out.stop_reason = static_cast<fsnav_msg_StopReason>(d.stop_reason);
  const SlowLayerCounters& c = d.counters;
  out.counters = fsnav_msg_EpisodeCounters{static_cast<uint32_t>(c.calls),         static_cast<uint32_t>(c.image_calls),
                                           c.think_s,
                                           static_cast<uint32_t>(c.gate_calls),    static_cast<uint32_t>(c.gate_vetoes),
                                           static_cast<uint32_t>(c.gate_fail_open), static_cast<uint32_t>(c.floor_calls),
                                           static_cast<uint32_t>(c.rescans_fired), static_cast<uint32_t>(c.rescans_yielding),
                                           static_cast<uint32_t>(c.triggers),      static_cast<uint32_t>(c.fallbacks),
                                           msg::to_counts(c.fallback_causes)};
}

void fill_trace(fsnav_msg_StepTrace& out, const std::string& episode_id, const StepTraceOut& t) {
  dds::assign(out.episode_id, episode_id);
  out.step = static_cast<int32_t>(t.step);
  out.pose = to_msg(t.pose);
  out.floor = t.floor;
  out.mode = static_cast<fsnav_msg_ControlMode>(t.mode);
  out.target_x = t.target_x;
  out.target_y = t.target_y;
  out.action_kind = static_cast<fsnav_msg_ActionKind>(t.action);
  out.triggered = t.triggered;
  out.trigger_kind = static_cast<fsnav_msg_TriggerKind>(t.trigger);
}

void fill_trigger(fsnav_msg_Trigger& out, const std::string& episode_id, const TriggerEvent& e) {
  dds::assign(out.episode_id, episode_id);
  out.step = static_cast<int32_t>(e.step);
  out.kind = static_cast<fsnav_msg_TriggerKind>(e.kind);
  out.pose = to_msg(e.pose);
  out.floor = e.floor;
  // Nearest frontiers first, within the IDL bound of 64.
  std::vector<FrontierSummary> frontiers = e.frontiers;
  std::sort(frontiers.begin(), frontiers.end(), [](const auto& a, const auto& b) { return a.distance_m < b.distance_m; });
  frontiers.resize(std::min<size_t>(frontiers.size(), 64));
  dds::resize_sequence(out.frontiers, frontiers.size());
  for (size_t i = 0; i < frontiers.size(); ++i) {
    const FrontierSummary& f = frontiers[i];
    out.frontiers._buffer[i] = fsnav_msg_FrontierInfo{f.id, f.x, f.y, f.value, f.distance_m, f.discovery_keyframe_id};
  }
  const size_t floors = std::min<size_t>(e.floors.size(), 8);
  dds::resize_sequence(out.floors, floors);
  for (size_t i = 0; i < floors; ++i) {
    const FloorSummary& f = e.floors[i];
    out.floors._buffer[i] = fsnav_msg_FloorInfo{f.floor, f.explored_m2, f.frontier_count, f.exhausted, f.open};
  }
  std::vector<float> tried(e.tried_headings_rad.end() - std::min<size_t>(e.tried_headings_rad.size(), 8),
                           e.tried_headings_rad.end());
  dds::assign_sequence(out.tried_headings_rad, tried);
  out.keyframe_id = e.keyframe_id;
}

void fill_keyframe(fsnav_msg_Keyframe& out, const std::string& episode_id, const KeyframeWrite& k) {
  dds::assign(out.episode_id, episode_id);
  out.step = static_cast<int32_t>(k.step);
  out.keyframe_id = k.keyframe_id;
  out.floor = k.floor;
  out.pose = to_msg(k.pose);
  out.hfov_rad = k.hfov_rad;
  dds::assign_sequence(out.jpeg, k.jpeg);
  fill_sightings(out.visible_objects, k.visible_objects);
  const KeyframeDepthWrite& d = k.depth;
  out.depth.width = static_cast<uint16_t>(d.width);
  out.depth.height = static_cast<uint16_t>(d.height);
  out.depth.fx = static_cast<float>(d.fx);
  out.depth.fy = static_cast<float>(d.fy);
  out.depth.cx = static_cast<float>(d.cx);
  out.depth.cy = static_cast<float>(d.cy);
  out.depth.camera_height_m = static_cast<float>(d.camera_height_m);
  out.depth.tilt_rad = static_cast<float>(d.tilt_rad);
  dds::assign_sequence(out.depth.depth_mm, d.depth_mm);
}

void fill_semantic(fsnav_msg_SemanticObservation& out, const std::string& episode_id, const SemanticWrite& s) {
  dds::assign(out.episode_id, episode_id);
  out.step = static_cast<int32_t>(s.step);
  out.floor = s.floor;
  out.pose = to_msg(s.pose);
  out.keyframe_id = s.keyframe_id;
  out.grid_origin_x = s.grid_origin_x;
  out.grid_origin_y = s.grid_origin_y;
  out.grid_resolution_m = s.grid_resolution_m;
  const size_t rooms = std::min<size_t>(s.room_probabilities.size(), 16);
  dds::resize_sequence(out.room_probabilities, rooms);
  for (size_t i = 0; i < rooms; ++i) {
    dds::assign(out.room_probabilities._buffer[i].room_type, s.room_probabilities[i].room_type);
    out.room_probabilities._buffer[i].probability = s.room_probabilities[i].probability;
  }
  dds::resize_sequence(out.footprint, s.footprint.size());
  for (size_t i = 0; i < s.footprint.size(); ++i) out.footprint._buffer[i] = fsnav_msg_CellIndex{s.footprint[i].row, s.footprint[i].col};
  fill_sightings(out.objects, s.objects);
}

void fill_gate_request(fsnav_msg_GateRequest& out, const std::string& episode_id, long step,
                       const GateCandidate& c) {
  dds::assign(out.episode_id, episode_id);
  out.step = static_cast<int32_t>(step);
  out.candidate_id = c.candidate_id;
  dds::assign(out.detection.category, c.detection.category);
  out.detection.score = c.detection.score;
  const BoxPx& b = c.detection.box;
  out.detection.box = fsnav_msg_BoundingBox{static_cast<int16_t>(b.x0), static_cast<int16_t>(b.y0),
                                            static_cast<int16_t>(b.x1), static_cast<int16_t>(b.y1)};
  out.detection.median_depth_m = c.detection.median_depth_m;
  // The mask went into the points; the request repeats it only within the IDL bound.
  if (c.detection.mask_runs.size() <= kMaxMaskRuns) dds::assign_sequence(out.detection.mask_runs, c.detection.mask_runs);
  dds::assign_sequence(out.crop_jpeg, c.crop_jpeg);
  out.x = c.x;
  out.y = c.y;
  out.z = c.z;
  out.floor = c.floor;
  const size_t n = std::min(c.points.size(), kGatePointsMax);
  dds::resize_sequence(out.instance_points, n);
  for (size_t i = 0; i < n; ++i) out.instance_points._buffer[i] = fsnav_msg_Point3f{c.points[i].x, c.points[i].y, c.points[i].z};
}

}  // namespace fsnav::reactive_base
