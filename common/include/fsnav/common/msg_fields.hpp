#pragma once
// Field lists of every IDL type: one visit() per type names its fields once, so generic
// code (the spy's JSON printer, the tests' filler and comparer) walks any sample field by
// field. visit(a, b, f) calls f(a.field, b.field, "field") for each field in IDL order;
// a one-sample walk passes the same sample twice. Kept in step with idl/fsnav.idl by hand;
// tests/spy/test_msg_fields.cpp walks idlc's descriptor of every topic type and fails on a
// field missing, out of order or of another kind.
#include <type_traits>
#include <utility>

#include "fsnav/common/topics.hpp"

namespace fsnav::msg {
// True for idlc's generated sequence structs ({_maximum, _length, _buffer, _release}).
template <class T, class = void>
struct is_sequence : std::false_type {};
template <class T>
struct is_sequence<T, std::void_t<decltype(std::declval<T&>()._buffer), decltype(std::declval<T&>()._release)>>
    : std::true_type {};
}  // namespace fsnav::msg

#define FIELD(name) f(a.name, b.name, #name)

template <class F> void visit(fsnav_msg_OdomPose& a, fsnav_msg_OdomPose& b, F& f) {
  FIELD(x); FIELD(y); FIELD(z); FIELD(yaw);
}
template <class F> void visit(fsnav_msg_AblationSwitches& a, fsnav_msg_AblationSwitches& b, F& f) {
  FIELD(frontier_choice); FIELD(evidence); FIELD(semantic_grid); FIELD(rescan); FIELD(slow_layer); FIELD(occlusion_check);
}
template <class F> void visit(fsnav_msg_EpisodeSpec& a, fsnav_msg_EpisodeSpec& b, F& f) {
  FIELD(episode_id); FIELD(step); FIELD(run_id); FIELD(arm); FIELD(building); FIELD(goal_category); FIELD(floor);
  FIELD(start); FIELD(max_steps); FIELD(seed); FIELD(ablation); FIELD(success_rule);
}
template <class F> void visit(fsnav_msg_CameraInfo& a, fsnav_msg_CameraInfo& b, F& f) {
  FIELD(width); FIELD(height); FIELD(fx); FIELD(fy); FIELD(cx); FIELD(cy); FIELD(hfov_rad); FIELD(min_depth_m);
  FIELD(max_depth_m); FIELD(height_m); FIELD(tilt_rad);
}
template <class F> void visit(fsnav_msg_Observation& a, fsnav_msg_Observation& b, F& f) {
  FIELD(episode_id); FIELD(step); FIELD(sim_time_s); FIELD(pose); FIELD(floor); FIELD(collisions); FIELD(camera);
  FIELD(rgb_encoding); FIELD(rgb); FIELD(depth_mm);
}
template <class F> void visit(fsnav_msg_FrameRequest& a, fsnav_msg_FrameRequest& b, F& f) {
  FIELD(request_id); FIELD(requester); FIELD(episode_id); FIELD(step);
}
template <class F> void visit(fsnav_msg_FrameReply& a, fsnav_msg_FrameReply& b, F& f) {
  FIELD(request_id); FIELD(requester); FIELD(episode_id); FIELD(step); FIELD(rgb_encoding); FIELD(rgb); FIELD(error);
}
template <class F> void visit(fsnav_msg_BoundingBox& a, fsnav_msg_BoundingBox& b, F& f) { FIELD(x0); FIELD(y0); FIELD(x1); FIELD(y1); }
template <class F> void visit(fsnav_msg_ObjectDetection& a, fsnav_msg_ObjectDetection& b, F& f) {
  FIELD(category); FIELD(score); FIELD(box); FIELD(median_depth_m); FIELD(mask_runs);
}
template <class F> void visit(fsnav_msg_RoomProbability& a, fsnav_msg_RoomProbability& b, F& f) { FIELD(room_type); FIELD(probability); }
template <class F> void visit(fsnav_msg_PerceptionFrame& a, fsnav_msg_PerceptionFrame& b, F& f) {
  FIELD(episode_id); FIELD(step); FIELD(detections); FIELD(image_text_score); FIELD(room_probabilities); FIELD(compute_ms);
}
template <class F> void visit(fsnav_msg_FallbackCounts& a, fsnav_msg_FallbackCounts& b, F& f) {
  FIELD(declined); FIELD(empty_memory); FIELD(outage); FIELD(unparsable); FIELD(budget); FIELD(watchdog);
  FIELD(breaker); FIELD(no_skill); FIELD(deliberator_lost); FIELD(timeout); FIELD(no_deliberator);
}
template <class F> void visit(fsnav_msg_EpisodeCounters& a, fsnav_msg_EpisodeCounters& b, F& f) {
  FIELD(calls); FIELD(image_calls); FIELD(think_s); FIELD(gate_calls); FIELD(gate_vetoes); FIELD(gate_fail_open);
  FIELD(floor_calls); FIELD(rescans_fired); FIELD(rescans_yielding); FIELD(triggers); FIELD(fallbacks);
  FIELD(fallback_causes);
}
template <class F> void visit(fsnav_msg_Action& a, fsnav_msg_Action& b, F& f) {
  FIELD(episode_id); FIELD(step); FIELD(kind); FIELD(stop_reason); FIELD(counters);
}
template <class F> void visit(fsnav_msg_Clock& a, fsnav_msg_Clock& b, F& f) { FIELD(sim_time_s); FIELD(real_time); }
template <class F> void visit(fsnav_msg_ObjectSighting& a, fsnav_msg_ObjectSighting& b, F& f) {
  FIELD(category); FIELD(x); FIELD(y); FIELD(z); FIELD(score);
}
template <class F> void visit(fsnav_msg_KeyframeDepth& a, fsnav_msg_KeyframeDepth& b, F& f) {
  FIELD(width); FIELD(height); FIELD(fx); FIELD(fy); FIELD(cx); FIELD(cy); FIELD(camera_height_m); FIELD(tilt_rad);
  FIELD(depth_mm);
}
template <class F> void visit(fsnav_msg_Keyframe& a, fsnav_msg_Keyframe& b, F& f) {
  FIELD(episode_id); FIELD(step); FIELD(keyframe_id); FIELD(floor); FIELD(pose); FIELD(hfov_rad); FIELD(jpeg);
  FIELD(visible_objects); FIELD(depth);
}
template <class F> void visit(fsnav_msg_CellIndex& a, fsnav_msg_CellIndex& b, F& f) { FIELD(row); FIELD(col); }
template <class F> void visit(fsnav_msg_SemanticObservation& a, fsnav_msg_SemanticObservation& b, F& f) {
  FIELD(episode_id); FIELD(step); FIELD(floor); FIELD(pose); FIELD(keyframe_id); FIELD(grid_origin_x);
  FIELD(grid_origin_y); FIELD(grid_resolution_m); FIELD(room_probabilities); FIELD(footprint); FIELD(objects);
}
template <class F> void visit(fsnav_msg_MemoryQuery& a, fsnav_msg_MemoryQuery& b, F& f) {
  FIELD(request_id); FIELD(requester); FIELD(episode_id); FIELD(step); FIELD(kind); FIELD(floor); FIELD(x); FIELD(y);
  FIELD(keyframe_id); FIELD(max_items);
}
template <class F> void visit(fsnav_msg_InstanceSummary& a, fsnav_msg_InstanceSummary& b, F& f) {
  FIELD(category); FIELD(x); FIELD(y); FIELD(count);
}
template <class F> void visit(fsnav_msg_KeyframeRef& a, fsnav_msg_KeyframeRef& b, F& f) {
  FIELD(keyframe_id); FIELD(score); FIELD(pose); FIELD(step); FIELD(room_type);
}
template <class F> void visit(fsnav_msg_StairOpening& a, fsnav_msg_StairOpening& b, F& f) {
  FIELD(x); FIELD(y); FIELD(area_m2);
}
template <class F> void visit(fsnav_msg_FloorSummary& a, fsnav_msg_FloorSummary& b, F& f) {
  FIELD(floor); FIELD(rooms_seen); FIELD(confirmed_objects); FIELD(explored_m2); FIELD(frontier_count);
  FIELD(plane_z); FIELD(explored_m3); FIELD(stair_openings);
}
template <class F> void visit(fsnav_msg_MemoryReply& a, fsnav_msg_MemoryReply& b, F& f) {
  FIELD(request_id); FIELD(requester); FIELD(episode_id); FIELD(step); FIELD(status); FIELD(message); FIELD(rung);
  FIELD(room_estimate); FIELD(room_confidence); FIELD(coverage); FIELD(instances); FIELD(keyframes); FIELD(floors);
  FIELD(jpeg); FIELD(step_context);
}
template <class F> void visit(fsnav_msg_Point3f& a, fsnav_msg_Point3f& b, F& f) { FIELD(x); FIELD(y); FIELD(z); }
template <class F> void visit(fsnav_msg_GateRequest& a, fsnav_msg_GateRequest& b, F& f) {
  FIELD(request_id); FIELD(requester); FIELD(episode_id); FIELD(step); FIELD(candidate_id); FIELD(detection);
  FIELD(crop_jpeg); FIELD(x); FIELD(y); FIELD(floor); FIELD(z); FIELD(instance_points);
}
template <class F> void visit(fsnav_msg_GateReply& a, fsnav_msg_GateReply& b, F& f) {
  FIELD(request_id); FIELD(requester); FIELD(episode_id); FIELD(step); FIELD(candidate_id); FIELD(verdict); FIELD(reason);
  FIELD(confidence);
}
template <class F> void visit(fsnav_msg_FrontierInfo& a, fsnav_msg_FrontierInfo& b, F& f) {
  FIELD(frontier_id); FIELD(x); FIELD(y); FIELD(value); FIELD(distance_m); FIELD(discovery_keyframe_id);
}
template <class F> void visit(fsnav_msg_FloorInfo& a, fsnav_msg_FloorInfo& b, F& f) {
  FIELD(floor); FIELD(explored_m2); FIELD(frontier_count); FIELD(exhausted); FIELD(open);
}
template <class F> void visit(fsnav_msg_Trigger& a, fsnav_msg_Trigger& b, F& f) {
  FIELD(request_id); FIELD(requester); FIELD(episode_id); FIELD(step); FIELD(kind); FIELD(pose); FIELD(floor);
  FIELD(frontiers); FIELD(floors); FIELD(tried_headings_rad); FIELD(keyframe_id);
}
template <class F> void visit(fsnav_msg_Command& a, fsnav_msg_Command& b, F& f) {
  FIELD(request_id); FIELD(requester); FIELD(episode_id); FIELD(step); FIELD(kind); FIELD(fallback); FIELD(target_x);
  FIELD(target_y); FIELD(target_floor); FIELD(validity_steps); FIELD(heading_rad); FIELD(macro); FIELD(region_radius_m);
  FIELD(calls); FIELD(image_calls); FIELD(think_s); FIELD(rationale);
}
template <class F> void visit(fsnav_msg_RecallCounts& a, fsnav_msg_RecallCounts& b, F& f) { FIELD(views); FIELD(views_in_sight); }
template <class F> void visit(fsnav_msg_EpisodeResult& a, fsnav_msg_EpisodeResult& b, F& f) {
  FIELD(episode_id); FIELD(step); FIELD(run_id); FIELD(arm); FIELD(success); FIELD(spl); FIELD(steps);
  FIELD(path_length_m); FIELD(geodesic_m); FIELD(failure_class); FIELD(counters); FIELD(success_rule);
  FIELD(dts_m); FIELD(end_pose); FIELD(end_floor); FIELD(goal_distance_m); FIELD(recalls);
}
template <class F> void visit(fsnav_msg_StepTrace& a, fsnav_msg_StepTrace& b, F& f) {
  FIELD(episode_id); FIELD(step); FIELD(pose); FIELD(floor); FIELD(mode); FIELD(target_x); FIELD(target_y);
  FIELD(action_kind); FIELD(triggered); FIELD(trigger_kind);
}
template <class F> void visit(fsnav_msg_SightTarget& a, fsnav_msg_SightTarget& b, F& f) { FIELD(x); FIELD(y); }
template <class F> void visit(fsnav_msg_OracleQuery& a, fsnav_msg_OracleQuery& b, F& f) {
  FIELD(request_id); FIELD(requester); FIELD(episode_id); FIELD(step); FIELD(kind); FIELD(floor); FIELD(pose);
  FIELD(from_x); FIELD(from_y); FIELD(category); FIELD(targets);
}
template <class F> void visit(fsnav_msg_OracleReply& a, fsnav_msg_OracleReply& b, F& f) {
  FIELD(request_id); FIELD(requester); FIELD(episode_id); FIELD(step); FIELD(ok); FIELD(answer_json);
}
#undef FIELD
