// The recall ladder: exact footprint -> relaxed footprint -> discovery frame -> empty,
// and the "w/o Semantic Grid" switch.
#include <gtest/gtest.h>

#include "memory_fixtures.hpp"

namespace {

using namespace fsnav;
using namespace fsnav::memory_store;
using fixtures::keyframe;
using fixtures::observation;
using fixtures::square;
using fixtures::test_grid;

// A view at (1, 5) facing +x whose footprint is only the semantic cell holding `covered`.
void add_view(CoordinateMemory& memory, KeyframeId id, double covered_x, double covered_y) {
  ASSERT_FALSE(memory.add_keyframe(keyframe(id, 0, 1.0, 5.0, 0.0, static_cast<int>(id))));
  const double x0 = std::floor(covered_x / 0.4) * 0.4, y0 = std::floor(covered_y / 0.4) * 0.4;
  ASSERT_FALSE(memory.add_observation(observation(0, id, square(test_grid(), x0, y0, x0 + 0.4, y0 + 0.4),
                                                  {{"kitchen", 1}})));
}

RetrievalQuery at(double x, double y, KeyframeId discovery = kNoKeyframe) {
  return RetrievalQuery{0, x, y, discovery, 0};
}

TEST(RecallLadder, ExactFootprintAnswersFirst) {
  CoordinateMemory memory(fixtures::small_config());
  add_view(memory, 1, 4.1, 5.1);
  add_view(memory, 2, 4.9, 5.1);  // the neighbouring cell
  const Retrieval r = memory.retrieve(at(4.1, 5.1));
  EXPECT_EQ(r.status, QueryStatus::Ok);
  EXPECT_EQ(r.rung, RecallRung::ExactFootprint);
  ASSERT_EQ(r.keyframes.size(), 1u);
  EXPECT_EQ(r.keyframes[0].id, 1u);
}

TEST(RecallLadder, RelaxedFootprintSearchesNeighbouringCells) {
  CoordinateMemory memory(fixtures::small_config());
  add_view(memory, 1, 4.9, 5.1);  // two cells east of the query's cell (relaxed radius is 2)
  const Retrieval r = memory.retrieve(at(4.1, 5.1));
  EXPECT_EQ(r.rung, RecallRung::RelaxedFootprint);
  ASSERT_EQ(r.keyframes.size(), 1u);
  EXPECT_EQ(r.keyframes[0].id, 1u);
  // Three cells away is beyond the relaxed rung.
  EXPECT_EQ(memory.retrieve(at(3.7, 5.1)).rung, RecallRung::Empty);
}

TEST(RecallLadder, ExactRungIsGatedAndFallsThroughWhenTheViewDoesNotFaceTheQuery) {
  CoordinateMemory memory(fixtures::small_config());
  // The view covers the cell at (1.3, 5.1) but stands 0.3 m from it: outside the distance band.
  add_view(memory, 1, 1.3, 5.1);
  const Retrieval r = memory.retrieve(at(1.3, 5.1));
  EXPECT_EQ(r.rung, RecallRung::Empty);
  EXPECT_TRUE(r.keyframes.empty());
  EXPECT_EQ(r.status, QueryStatus::Ok) << "the room estimate is still an answer";
  EXPECT_EQ(r.room.room_type, "kitchen");
}

TEST(RecallLadder, DiscoveryFrameAnswersWhenNoFootprintDoes) {
  CoordinateMemory memory(fixtures::small_config());
  add_view(memory, 1, 4.1, 5.1);
  ASSERT_FALSE(memory.add_keyframe(keyframe(7, 0, 20.0, 20.0, 0.0)));
  const Retrieval r = memory.retrieve(at(12.0, 12.0, 7));
  EXPECT_EQ(r.rung, RecallRung::DiscoveryFrame);
  ASSERT_EQ(r.keyframes.size(), 1u);
  EXPECT_EQ(r.keyframes[0].id, 7u);
  // A discovery frame of another floor, or one not stored, does not answer.
  EXPECT_EQ(memory.retrieve(at(12.0, 12.0, 99)).rung, RecallRung::Empty);
}

TEST(RecallLadder, EmptyWhenNothingIsKnownTellsTheCallerToGoTextOnly) {
  CoordinateMemory memory(fixtures::small_config());
  add_view(memory, 1, 4.1, 5.1);
  const Retrieval r = memory.retrieve(at(30.0, 30.0));
  EXPECT_EQ(r.status, QueryStatus::Empty);
  EXPECT_EQ(r.rung, RecallRung::Empty);
  EXPECT_NE(r.message.find("text-only"), std::string::npos) << r.message;
}

TEST(RecallLadder, SupportingViewsOfNearbyInstancesAreCandidates) {
  CoordinateMemory memory(fixtures::small_config());
  // Keyframes 1 and 2 saw a chair at (4.0, 6.0); neither footprint covers the query's cell.
  ASSERT_FALSE(memory.add_keyframe(keyframe(1, 0, 1.0, 5.0, 0.0)));
  ASSERT_FALSE(memory.add_keyframe(keyframe(2, 0, 1.0, 6.0, 0.0)));
  for (KeyframeId id : {1u, 2u}) {
    ASSERT_FALSE(memory.add_observation(observation(0, id, {}, {}, {{"chair", 4.0, 6.0, 0.4, 0.8f}})));
  }
  const Retrieval r = memory.retrieve(at(4.1, 5.3));
  ASSERT_EQ(r.instances.size(), 1u);
  EXPECT_EQ(r.rung, RecallRung::ExactFootprint);
  ASSERT_EQ(r.keyframes.size(), 2u);
  EXPECT_EQ(r.keyframes[0].id, 1u) << "keyframe 1 faces the query more squarely";
}

TEST(RecallLadder, WithoutSemanticGridKeyframesAreStillRecalledButGridQueriesAnswerDisabled) {
  CoordinateMemory memory(fixtures::small_config());
  memory.reset(false);
  add_view(memory, 1, 4.1, 5.1);
  ASSERT_FALSE(memory.add_observation(observation(0, 1, {}, {}, {{"sink", 4.0, 5.0, 0, 1}, {"sink", 4.0, 5.0, 0, 1}})));
  const Retrieval r = memory.retrieve(at(4.1, 5.1));
  EXPECT_EQ(r.status, QueryStatus::Disabled);
  EXPECT_EQ(r.room.room_type, "");
  EXPECT_TRUE(r.instances.empty());
  EXPECT_FLOAT_EQ(r.coverage, 0.0f);
  EXPECT_EQ(r.rung, RecallRung::ExactFootprint);
  ASSERT_EQ(r.keyframes.size(), 1u);
  EXPECT_EQ(memory.room_label(*memory.keyframes().find(1)).room_type, "");
  const FloorSummaries s = memory.floor_summaries(0);
  EXPECT_EQ(s.status, QueryStatus::Disabled);
  ASSERT_EQ(s.floors.size(), 1u);
  EXPECT_TRUE(s.floors[0].rooms_seen.empty());
  EXPECT_TRUE(s.floors[0].confirmed_objects.empty());
  EXPECT_EQ(memory.recall_view(1).status, QueryStatus::Ok);
  EXPECT_EQ(memory.montage(0, 8).status, QueryStatus::Ok);

  memory.reset(true);  // the next episode runs the full system again
  EXPECT_TRUE(memory.keyframes().total() == 0);
  add_view(memory, 1, 4.1, 5.1);
  EXPECT_EQ(memory.retrieve(at(4.1, 5.1)).status, QueryStatus::Ok);
}

TEST(RecallLadder, KeyframesCarryTheBackFilledRoomLabel) {
  CoordinateMemory memory(fixtures::small_config());
  ASSERT_FALSE(memory.add_keyframe(keyframe(1, 0, 1.0, 1.0, 0.0)));
  EXPECT_EQ(memory.room_label(*memory.keyframes().find(1)).room_type, "") << "not known yet";
  ASSERT_FALSE(memory.add_observation(observation(0, 1, square(test_grid(), 0.0, 0.0, 3.0, 3.0), {{"bathroom", 1}})));
  EXPECT_EQ(memory.room_label(*memory.keyframes().find(1)).room_type, "bathroom") << "filled in once known";
}

// Occlusion-aware recall: keyframe 1 at (1, 5) facing +x sees a wall 2.05 m ahead (x = 3.05).
// Its footprint claims the cells beyond the wall too (what a 2-D view cone would say).
CoordinateMemory memory_with_wall(bool check) {
  MemoryConfig config = fixtures::small_config();
  config.retrieval.occlusion_check = check;
  CoordinateMemory memory(config);
  EXPECT_FALSE(memory.add_keyframe(fixtures::facing_wall(keyframe(1, 0, 1.0, 5.0, 0.0, 1), 2.05)));
  EXPECT_FALSE(memory.add_observation(observation(0, 1, square(test_grid(), 2.0, 4.8, 5.2, 5.6), {{"kitchen", 1}})));
  return memory;
}

TEST(OcclusionCheck, AKeyframeBehindAWallIsNotRecalledForAPointBeyondIt) {
  CoordinateMemory memory = memory_with_wall(true);
  const Retrieval beyond = memory.retrieve(at(4.5, 5.1));
  EXPECT_TRUE(beyond.keyframes.empty()) << "the wall stands between keyframe 1 and (4.5, 5.1)";
  EXPECT_EQ(beyond.rung, RecallRung::Empty);
  const Retrieval in_front = memory.retrieve(at(2.5, 5.1));
  ASSERT_EQ(in_front.keyframes.size(), 1u) << "in front of the wall it is a view";
  EXPECT_EQ(in_front.rung, RecallRung::ExactFootprint);
}

// A wall whose edge runs along the camera's axis: the left half of the view (+y) meets it
// 2 m ahead, the right half sees nothing. The camera stands in the middle of a voxel across y
// (y 5.1, voxels 0.2 m from 0), so the voxel holding the wall's edge reaches 0.1 m past it.
KeyframeRecord facing_a_wall_edge() {
  KeyframeRecord k = keyframe(1, 0, 1.0, 5.1, 0.0, 1);
  const fsnav::testing::WallDepth view;
  std::vector<uint16_t> depth = view.at(2.0);
  for (int v = 0; v < view.height; ++v)
    for (int u = view.width / 2; u < view.width; ++u) depth[static_cast<size_t>(v) * view.width + u] = 0;
  k.depth = KeyframeDepth{view.width, view.height, view.fx(), view.fx(), view.cx(), view.cy(), 0.88, 0.0, depth};
  return k;
}

// A point on the edge of the wall's shadow (where a frontier lies) is in view: the ray to it
// passes the wall's edge 7 cm off, inside the edge's voxel. A point in the shadow is not.
TEST(OcclusionCheck, APointOnTheEdgeOfAWallsShadowIsInView) {
  MemoryConfig config = fixtures::small_config();
  ASSERT_DOUBLE_EQ(config.map3d.resolution_m, 0.2) << "the geometry below assumes 0.2 m voxels";
  CoordinateMemory memory(config);
  ASSERT_FALSE(memory.add_keyframe(facing_a_wall_edge()));
  ASSERT_FALSE(memory.add_observation(observation(0, 1, square(test_grid(), 2.0, 4.0, 5.2, 6.4), {{"kitchen", 1}})));
  const Retrieval edge = memory.retrieve(at(4.0, 5.0));
  ASSERT_EQ(edge.keyframes.size(), 1u) << "the shadow's edge is seen past the wall's edge";
  EXPECT_EQ(edge.rung, RecallRung::ExactFootprint);
  EXPECT_TRUE(memory.retrieve(at(4.0, 5.9)).keyframes.empty()) << "0.8 m into the shadow: the wall hides it";
}

TEST(OcclusionCheck, TheSameKeyframeIsRecalledWithTheCheckOff) {
  CoordinateMemory memory = memory_with_wall(false);
  const Retrieval beyond = memory.retrieve(at(4.5, 5.1));
  ASSERT_EQ(beyond.keyframes.size(), 1u);
  EXPECT_EQ(beyond.keyframes[0].id, 1u);
  EXPECT_EQ(beyond.rung, RecallRung::ExactFootprint);
}

TEST(OcclusionCheck, TheArmSwitchTurnsItOffForOneEpisode) {
  CoordinateMemory memory = memory_with_wall(true);
  memory.reset(true, /*occlusion_check=*/false);  // the no_occlusion_check arm's episode spec
  EXPECT_FALSE(memory.occlusion_check_enabled());
  ASSERT_FALSE(memory.add_keyframe(fixtures::facing_wall(keyframe(1, 0, 1.0, 5.0, 0.0, 1), 2.05)));
  ASSERT_FALSE(memory.add_observation(observation(0, 1, square(test_grid(), 2.0, 4.8, 5.2, 5.6), {{"kitchen", 1}})));
  EXPECT_EQ(memory.retrieve(at(4.5, 5.1)).keyframes.size(), 1u);
  memory.reset(true, true);
  EXPECT_TRUE(memory.occlusion_check_enabled());
  MemoryConfig off = fixtures::small_config();
  off.retrieval.occlusion_check = false;
  CoordinateMemory config_off(off);
  config_off.reset(true, true);
  EXPECT_FALSE(config_off.occlusion_check_enabled()) << "the config's switch wins over the arm's";
}

TEST(OcclusionCheck, TheDiscoveryFrameRungAppliesItToo) {
  for (const bool check : {true, false}) {
    MemoryConfig config = fixtures::small_config();
    config.retrieval.occlusion_check = check;
    CoordinateMemory memory(config);
    ASSERT_FALSE(memory.add_keyframe(fixtures::facing_wall(keyframe(1, 0, 1.0, 5.0, 0.0, 1), 2.05)));
    // No footprint: only the discovery frame can answer.
    const Retrieval r = memory.retrieve(at(4.5, 5.1, 1));
    EXPECT_EQ(r.rung, check ? RecallRung::Empty : RecallRung::DiscoveryFrame) << "check " << check;
  }
}

}  // namespace

