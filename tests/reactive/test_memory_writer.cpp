// MemoryWriter: a keyframe when the robot moved or turned far enough, a semantic observation
// at every mapped step, one footprint cell per semantic block, no goal objects in it.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <utility>

#include "fsnav/reactive_base/memory_writer.hpp"
#include "shipped_config.hpp"
#include "synthetic_world.hpp"

namespace fsnav::reactive_base {
namespace {

using testing::shipped_config;

struct Writes {
  RobotState robot;
  MemoryWriter writer{shipped_config().memory, "chair", robot};
  ImageBuffers images;
  std::vector<uint8_t> rgb = testing::grey_jpeg(160, 120);
  GridTransform grid{-5, -5, 0.05};

  PerceptionOutput at(const Pose3& pose, const std::vector<VisibleCell>& visible = {},
                      const std::vector<ObjectSighting>& context = {}) {
    ++robot.step;
    robot.pose = pose;
    StepInput input;
    input.step = robot.step;
    input.pose = pose;
    input.camera = testing::test_camera();
    input.rgb = rgb;
    PerceptionOutput out;
    StepRgb step_rgb(input, images);
    writer.write(input, step_rgb, 0, grid, visible, context, out);
    return out;
  }
};

TEST(MemoryWriter, AKeyframeOnlyAfterMovingOrTurningFarEnough) {
  Writes w;
  EXPECT_EQ(w.at(Pose3{0, 0, 0, 0}).keyframes.size(), 1u) << "the first step";
  EXPECT_EQ(w.writer.keyframe_id(), 1u);
  EXPECT_TRUE(w.at(Pose3{0.5, 0, 0, 0.5}).keyframes.empty()) << "0.5 m and 0.5 rad: not far enough";
  EXPECT_EQ(w.at(Pose3{0.8, 0, 0, 0}).keyframes.size(), 1u) << "0.8 m from the last keyframe";
  const PerceptionOutput turned = w.at(Pose3{0.8, 0, 0, 0.8});
  ASSERT_EQ(turned.keyframes.size(), 1u) << "turned 0.8 rad";
  EXPECT_EQ(turned.keyframes[0].keyframe_id, 3u);
  ASSERT_EQ(turned.semantics.size(), 1u);
  EXPECT_EQ(turned.semantics[0].keyframe_id, 3u) << "the observation refers to the latest keyframe";
}

TEST(MemoryWriter, WithoutAnImageNoKeyframeButStillAnObservation) {
  Writes w;
  w.rgb.clear();
  const PerceptionOutput out = w.at(Pose3{0, 0, 0, 0});
  EXPECT_TRUE(out.keyframes.empty());
  ASSERT_EQ(out.semantics.size(), 1u);
  EXPECT_EQ(out.semantics[0].keyframe_id, 0u) << "none yet";
}

TEST(MemoryWriter, OneFootprintCellPerSemanticBlockAndNoGoalObjects) {
  Writes w;
  std::vector<VisibleCell> visible;
  for (int c = 0; c < 16; ++c) visible.push_back(VisibleCell{Cell{3, c}});  // blocks (0,0) and (0,1)
  visible.push_back(VisibleCell{Cell{9, 9}});                                 // block (1,1)
  const std::vector<ObjectSighting> context{{"chair", 1, 1, 0, 0.9f}, {"table", 2, 1, 0, 0.8f}};
  const PerceptionOutput out = w.at(Pose3{0, 0, 0, 0}, visible, context);
  ASSERT_EQ(out.semantics.size(), 1u);
  const SemanticWrite& s = out.semantics[0];
  ASSERT_EQ(s.footprint.size(), 3u);
  EXPECT_EQ(s.footprint[0].row, 0);
  EXPECT_EQ(s.footprint[1].col, 8);
  EXPECT_EQ(s.footprint[2].row, 8);
  ASSERT_EQ(s.objects.size(), 1u);
  EXPECT_EQ(s.objects[0].category, "table") << "the goal's detections go through the gate, not the memory";
  ASSERT_EQ(out.keyframes.size(), 1u);
  EXPECT_EQ(out.keyframes[0].visible_objects.size(), 2u) << "the keyframe lists everything in view";
  EXPECT_DOUBLE_EQ(s.grid_resolution_m, 0.05);
}

// The footprint is the visible cells' blocks in (row, column) order, once each, whatever the
// order the cells come in: against a std::set of the blocks (what it was built with before),
// on cells in row order, in random order, and in runs revisiting earlier blocks.
TEST(MemoryWriter, TheFootprintIsTheSortedSetOfTheVisibleBlocks) {
  Writes w;
  uint32_t state = 3;
  const auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return static_cast<int>(state >> 8);
  };
  const int block = shipped_config().memory.semantic_block;
  for (int trial = 0; trial < 30; ++trial) {
    std::vector<VisibleCell> visible;
    const int n = next() % 3000;
    for (int i = 0; i < n; ++i) {
      const Cell c = trial % 3 == 0 ? Cell{i / 97, i % 97} : Cell{next() % 200, next() % 200};
      visible.push_back(VisibleCell{c});
      if (trial % 3 == 2 && i % 7 == 0) visible.push_back(visible[static_cast<size_t>(next() % (i + 1))]);
    }
    std::set<std::pair<int, int>> blocks;
    for (const VisibleCell& v : visible) blocks.emplace(v.cell.row / block, v.cell.col / block);
    const PerceptionOutput out = w.at(Pose3{0, 0, 0, 0}, visible);
    ASSERT_EQ(out.semantics.size(), 1u);
    const std::vector<CellRef>& footprint = out.semantics[0].footprint;
    ASSERT_EQ(footprint.size(), blocks.size()) << "trial " << trial;
    size_t i = 0;
    for (const auto& [r, c] : blocks) {
      ASSERT_EQ(footprint[i].row, r * block) << "trial " << trial << " block " << i;
      ASSERT_EQ(footprint[i].col, c * block) << "trial " << trial << " block " << i;
      ++i;
    }
  }
}

TEST(MemoryWriter, TheKeyframeCarriesItsDepthSubsampledWithMatchingIntrinsics) {
  Writes w;
  const CameraModel camera = testing::test_camera();  // 160×120
  std::vector<uint16_t> depth(static_cast<size_t>(camera.width) * camera.height);
  for (size_t i = 0; i < depth.size(); ++i) depth[i] = static_cast<uint16_t>(500 + i);
  w.robot.step = 1;
  w.robot.pose = Pose3{0, 0, 0, 0};
  StepInput input;
  input.step = 1;
  input.camera = camera;
  input.rgb = w.rgb;
  input.depth_mm = depth;
  PerceptionOutput out;
  StepRgb step_rgb(input, w.images);
  w.writer.write(input, step_rgb, 0, w.grid, {}, {}, out);
  ASSERT_EQ(out.keyframes.size(), 1u);
  const KeyframeDepthWrite& d = out.keyframes[0].depth;
  ASSERT_EQ(d.width, 20) << "stride 8 of 160 columns";
  ASSERT_EQ(d.height, 15);
  ASSERT_EQ(d.depth_mm.size(), 300u);
  EXPECT_EQ(d.depth_mm[0], depth[0]);
  EXPECT_EQ(d.depth_mm[20 + 3], depth[8 * 160 + 3 * 8]) << "row 1, column 3 is camera pixel (24, 8)";
  EXPECT_DOUBLE_EQ(d.fx, camera.fx / 8);
  EXPECT_DOUBLE_EQ(d.cx, camera.cx / 8);
  EXPECT_DOUBLE_EQ(d.camera_height_m, camera.height_m);
}

TEST(MemoryWriter, ADepthTooLargeForTheIdlGetsAWiderStrideAndAMismatchedOneNone) {
  const CameraModel big = testing::test_camera(1280, 960);
  std::vector<uint16_t> depth(static_cast<size_t>(big.width) * big.height, 1000);
  const KeyframeDepthWrite d = subsample_depth(big, depth, 8);  // 160×120 would be 19 200 values
  EXPECT_LE(d.depth_mm.size(), kKeyframeDepthValues);
  EXPECT_EQ(d.depth_mm.size(), static_cast<size_t>(d.width) * d.height);
  EXPECT_EQ(d.width, 80) << "stride 16";
  depth.pop_back();
  EXPECT_EQ(subsample_depth(big, depth, 8).width, 0) << "depth of the wrong size: no depth";
}

}  // namespace
}  // namespace fsnav::reactive_base
