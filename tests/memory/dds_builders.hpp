#pragma once
// IDL samples for the memory_store's topics, filled through the common DDS helpers.
#include <string>
#include <vector>

#include "fsnav/common/dds/sample.hpp"
#include "fsnav/common/topics.hpp"
#include "memory_fixtures.hpp"

namespace fsnav::memory_store::fixtures {

inline dds::Sample<fsnav_msg_Keyframe> keyframe_sample(const std::string& episode, uint32_t id, int floor, double x,
                                                       double y, double yaw) {
  dds::Sample<fsnav_msg_Keyframe> k;
  dds::assign(k->episode_id, episode);
  k->step = static_cast<int32_t>(id);
  k->keyframe_id = id;
  k->floor = floor;
  k->pose = fsnav_msg_OdomPose{x, y, 0.88, yaw};
  k->hfov_rad = static_cast<float>(79.0 * M_PI / 180.0);
  dds::assign_sequence(k->jpeg, thumbnail());
  return k;
}

// A depth image on the keyframe: `width`×`height` intrinsics of a 79° camera, `values` as given.
inline void set_depth(fsnav_msg_Keyframe& k, int width, int height, const std::vector<uint16_t>& values) {
  k.depth.width = static_cast<uint16_t>(width);
  k.depth.height = static_cast<uint16_t>(height);
  k.depth.fx = k.depth.fy = static_cast<float>((width / 2.0) / std::tan(79.0 * M_PI / 360.0));
  k.depth.cx = static_cast<float>(width / 2.0);
  k.depth.cy = static_cast<float>(height / 2.0);
  k.depth.camera_height_m = 0.88f;
  dds::assign_sequence(k.depth.depth_mm, values);
}

inline void set_objects(fsnav_msg_SemanticObservation& o, const std::vector<Sighting>& objects) {
  dds::resize_sequence(o.objects, objects.size());
  for (size_t i = 0; i < objects.size(); ++i) {
    dds::assign(o.objects._buffer[i].category, objects[i].category);
    o.objects._buffer[i].x = objects[i].x;
    o.objects._buffer[i].y = objects[i].y;
    o.objects._buffer[i].z = objects[i].z;
    o.objects._buffer[i].score = objects[i].score;
  }
}

// A view's semantics over the occupancy cells of [x0, x1) × [y0, y1) on the test grid.
inline dds::Sample<fsnav_msg_SemanticObservation> observation_sample(const std::string& episode, uint32_t keyframe,
                                                                     int floor, double x0, double y0, double x1,
                                                                     double y1, const std::string& room) {
  dds::Sample<fsnav_msg_SemanticObservation> o;
  dds::assign(o->episode_id, episode);
  o->step = static_cast<int32_t>(keyframe);
  o->floor = floor;
  o->keyframe_id = keyframe;
  o->grid_origin_x = 0.0;
  o->grid_origin_y = 0.0;
  o->grid_resolution_m = 0.05;
  dds::resize_sequence(o->room_probabilities, 1);
  dds::assign(o->room_probabilities._buffer[0].room_type, room);
  o->room_probabilities._buffer[0].probability = 0.9f;
  const auto cells = square(test_grid(), x0, y0, x1, y1);
  dds::resize_sequence(o->footprint, cells.size());
  for (size_t i = 0; i < cells.size(); ++i) o->footprint._buffer[i] = fsnav_msg_CellIndex{cells[i].row, cells[i].col};
  return o;
}

inline dds::Sample<fsnav_msg_EpisodeSpec> episode_sample(const std::string& episode, bool semantic_grid = true,
                                                        const std::string& run_id = "") {
  dds::Sample<fsnav_msg_EpisodeSpec> spec;
  dds::assign(spec->episode_id, episode);
  dds::assign(spec->run_id, run_id);
  spec->ablation.semantic_grid = semantic_grid;
  spec->ablation.rescan = true;
  spec->ablation.slow_layer = true;
  spec->ablation.occlusion_check = true;
  return spec;
}

inline dds::Sample<fsnav_msg_MemoryQuery> query_sample(const std::string& episode, fsnav_msg_MemoryQueryKind kind,
                                                       int floor, double x = 0, double y = 0, uint32_t keyframe = 0) {
  dds::Sample<fsnav_msg_MemoryQuery> q;
  dds::assign(q->episode_id, episode);
  q->kind = kind;
  q->floor = floor;
  q->x = x;
  q->y = y;
  q->keyframe_id = keyframe;
  return q;
}

}  // namespace fsnav::memory_store::fixtures
