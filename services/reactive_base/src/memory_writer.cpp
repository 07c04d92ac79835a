// MemoryWriter: the keyframe and semantic-observation policy of the base.
#include "fsnav/reactive_base/memory_writer.hpp"

#include <cmath>
#include <tuple>
#include <algorithm>
#include <utility>
#include <vector>

#include "fsnav/common/geometry.hpp"
#include "fsnav/common/image.hpp"
#include "fsnav/reactive_base/rgb_input.hpp"

namespace fsnav::reactive_base {

KeyframeDepthWrite subsample_depth(const CameraModel& camera, std::span<const uint16_t> depth_mm, int stride) {
  KeyframeDepthWrite out;
  if (camera.width <= 0 || camera.height <= 0 || depth_mm.size() != static_cast<size_t>(camera.width) * camera.height)
    return out;  // the step's view was refused; its keyframe carries no depth
  // Pixel (u', v') of the result is pixel (u'·s, v'·s) of the camera's, so the intrinsics scale by 1/s exactly.
  int s = std::max(stride, 1);
  auto size_at = [&](int st) { return std::pair{(camera.width + st - 1) / st, (camera.height + st - 1) / st}; };
  while (static_cast<size_t>(size_at(s).first) * size_at(s).second > kKeyframeDepthValues) ++s;
  std::tie(out.width, out.height) = size_at(s);
  out.fx = camera.fx / s;
  out.fy = camera.fy / s;
  out.cx = camera.cx / s;
  out.cy = camera.cy / s;
  out.camera_height_m = camera.height_m;
  out.tilt_rad = camera.tilt_rad;
  out.depth_mm.reserve(static_cast<size_t>(out.width) * out.height);
  for (int v = 0; v < out.height; ++v) {
    for (int u = 0; u < out.width; ++u) out.depth_mm.push_back(depth_mm[static_cast<size_t>(v * s) * camera.width + u * s]);
  }
  return out;
}

void MemoryWriter::write(const StepInput& input, StepRgb& rgb, int floor, const GridTransform& grid,
                         const std::vector<VisibleCell>& visible, const std::vector<ObjectSighting>& context,
                         PerceptionOutput& out) {
  if (keyframe_due()) write_keyframe(input, rgb, floor, context, out);
  write_semantics(input, floor, grid, visible, context, out);
}

bool MemoryWriter::keyframe_due() const {
  const Pose3& pose = robot_.pose;
  return !last_keyframe_pose_ ||
         std::hypot(pose.x - last_keyframe_pose_->x, pose.y - last_keyframe_pose_->y) >= config_.keyframe_translation_m ||
         std::abs(wrap_angle(pose.yaw - last_keyframe_pose_->yaw)) >= config_.keyframe_rotation_rad;
}

void MemoryWriter::write_keyframe(const StepInput& input, StepRgb& rgb, int floor,
                                  const std::vector<ObjectSighting>& context, PerceptionOutput& out) {
  if (auto thumbnail = rgb.thumbnail_jpeg(config_.thumbnail_width, config_.thumbnail_height)) {
    KeyframeWrite k;
    k.keyframe_id = ++keyframe_id_;
    k.step = robot_.step;
    k.floor = floor;
    k.pose = robot_.pose;
    k.hfov_rad = static_cast<float>(input.camera.hfov_rad);
    k.jpeg = std::move(*thumbnail);
    k.visible_objects = context;
    k.depth = subsample_depth(input.camera, input.depth_mm, config_.depth_stride);
    last_keyframe_pose_ = robot_.pose;
    out.keyframes.push_back(std::move(k));
  } else if (!rgb.error().empty()) {
    out.input_errors.push_back(rgb.error() + "; no keyframe");
  }
}

void MemoryWriter::write_semantics(const StepInput& input, int floor, const GridTransform& grid,
                                   const std::vector<VisibleCell>& visible,
                                   const std::vector<ObjectSighting>& context, PerceptionOutput& out) const {
  SemanticWrite s;
  s.step = robot_.step;
  s.floor = floor;
  s.pose = robot_.pose;
  s.keyframe_id = keyframe_id_;
  s.grid_origin_x = grid.origin_x;
  s.grid_origin_y = grid.origin_y;
  s.grid_resolution_m = grid.resolution;
  s.room_probabilities = input.room_probabilities;
  // One occupancy cell per covered semantic block: the memory aggregates by ⌊cell/8⌋ anyway.
  const int block = config_.semantic_block;
  // The blocks in (row, column) order, once each: sorted and deduplicated, after dropping the
  // repeats of a run of cells in one block (visible cells come row by row), not a std::set's
  // node per cell.
  std::vector<std::pair<int, int>> blocks;
  for (const VisibleCell& v : visible) {
    const std::pair<int, int> b{v.cell.row / block, v.cell.col / block};
    if (blocks.empty() || blocks.back() != b) blocks.push_back(b);
  }
  std::sort(blocks.begin(), blocks.end());
  blocks.erase(std::unique(blocks.begin(), blocks.end()), blocks.end());
  for (const auto& [r, c] : blocks) s.footprint.push_back(CellRef{r * block, c * block});
  for (const ObjectSighting& o : context) {
    if (o.category != goal_category_) s.objects.push_back(o);
  }
  out.semantics.push_back(std::move(s));
}

}  // namespace fsnav::reactive_base
