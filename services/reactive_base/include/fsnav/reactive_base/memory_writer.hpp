#pragma once
// What the base writes into the coordinate memory each mapped step: a keyframe (thumbnail,
// pose, objects in view) when the robot moved or turned far enough since the last one, and a
// semantic observation (room probabilities, the covered cells, the non-goal objects) always.
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/rgb_input.hpp"
#include "fsnav/common/geometry.hpp"
#include "fsnav/reactive_base/robot_state.hpp"
#include "fsnav/reactive_base/types.hpp"
#include "fsnav/reactive_base/view_scan.hpp"

namespace fsnav::reactive_base {

// idl KeyframeDepth.depth_mm holds at most this many values.
inline constexpr size_t kKeyframeDepthValues = 4800;

// Every `stride`-th pixel of the step's depth on both axes, with the intrinsics at that
// resolution; the stride is widened until the image fits kKeyframeDepthValues. Empty (0×0)
// when the depth does not match the camera.
KeyframeDepthWrite subsample_depth(const CameraModel& camera, std::span<const uint16_t> depth_mm, int stride);

class MemoryWriter {
 public:
  MemoryWriter(const MemoryWriterConfig& config, std::string goal_category, const RobotState& robot)
      : config_(config), goal_category_(std::move(goal_category)), robot_(robot) {}

  // The writes of this step on `floor`, into `out`: `visible` the cells the view covered in
  // `grid`, `context` the objects detected in it, `rgb` the step's image (for a keyframe's thumbnail).
  void write(const StepInput& input, StepRgb& rgb, int floor, const GridTransform& grid,
             const std::vector<VisibleCell>& visible, const std::vector<ObjectSighting>& context, PerceptionOutput& out);
  // The latest keyframe written, 0 = none yet: what triggers and frontiers refer to.
  uint32_t keyframe_id() const { return keyframe_id_; }

 private:
  bool keyframe_due() const;
  void write_keyframe(const StepInput& input, StepRgb& rgb, int floor, const std::vector<ObjectSighting>& context,
                      PerceptionOutput& out);
  void write_semantics(const StepInput& input, int floor, const GridTransform& grid,
                       const std::vector<VisibleCell>& visible, const std::vector<ObjectSighting>& context,
                       PerceptionOutput& out) const;

  MemoryWriterConfig config_;
  std::string goal_category_;
  const RobotState& robot_;
  uint32_t keyframe_id_ = 0;
  std::optional<Pose3> last_keyframe_pose_;
};

}  // namespace fsnav::reactive_base
