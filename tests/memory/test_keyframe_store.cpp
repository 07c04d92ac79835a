// Keyframe store: per-floor eviction, view recall, montage layout, step context.
#include <gtest/gtest.h>

#include "fsnav/memory_store/montage.hpp"
#include "memory_fixtures.hpp"

namespace {

using namespace fsnav;
using namespace fsnav::memory_store;
using fixtures::keyframe;

MemoryConfig capacity(int per_floor) {
  MemoryConfig c = fixtures::small_config();
  c.keyframes.per_floor_capacity = per_floor;
  return c;
}

TEST(KeyframeStore, EvictionIsPerFloorAndOldestFirst) {
  CoordinateMemory memory(capacity(3));
  for (KeyframeId id = 1; id <= 3; ++id) ASSERT_FALSE(memory.add_keyframe(keyframe(id, 0, id, 0, 0, id)));
  // A new floor fills up and overflows: floor 0 keeps all three.
  for (KeyframeId id = 11; id <= 15; ++id) ASSERT_FALSE(memory.add_keyframe(keyframe(id, 1, id, 0, 0, id)));
  EXPECT_EQ(memory.keyframes().count(0), 3u);
  EXPECT_EQ(memory.keyframes().count(1), 3u);
  for (KeyframeId id : {1u, 2u, 3u, 13u, 14u, 15u}) EXPECT_TRUE(memory.keyframes().contains(id)) << id;
  for (KeyframeId id : {11u, 12u}) EXPECT_FALSE(memory.keyframes().contains(id)) << id;
  // Back on floor 0: its own oldest goes.
  ASSERT_FALSE(memory.add_keyframe(keyframe(4, 0, 4, 0, 0, 4)));
  EXPECT_FALSE(memory.keyframes().contains(1));
  EXPECT_EQ(memory.keyframes().count(1), 3u);
  EXPECT_EQ(memory.recall_view(11).status, QueryStatus::Empty);
  EXPECT_NE(memory.recall_view(11).message.find("evicted"), std::string::npos);
}

TEST(KeyframeStore, RecallViewReturnsTheStoredThumbnail) {
  CoordinateMemory memory(capacity(10));
  KeyframeRecord k = keyframe(5, 0, 1, 2, 0.5, 42);
  k.jpeg = fixtures::thumbnail(160, 120, 30);
  const auto bytes = k.jpeg;
  ASSERT_FALSE(memory.add_keyframe(std::move(k)));
  const ViewRecall v = memory.recall_view(5);
  ASSERT_EQ(v.status, QueryStatus::Ok);
  EXPECT_EQ(v.keyframe->jpeg, bytes);
  EXPECT_EQ(v.keyframe->step, 42);
}

TEST(Montage, LayoutHasAtMostFourColumns) {
  EXPECT_EQ(montage_layout(1).columns, 1);
  EXPECT_EQ(montage_layout(3).columns, 3);
  EXPECT_EQ(montage_layout(3).rows, 1);
  EXPECT_EQ(montage_layout(5).columns, 4);
  EXPECT_EQ(montage_layout(5).rows, 2);
  EXPECT_EQ(montage_layout(8).columns, 4);
  EXPECT_EQ(montage_layout(8).rows, 2);
}

TEST(Montage, UniformSubsampleSpreadsOverTheWholeFloor) {
  EXPECT_EQ(uniform_subsample(16, 8), (std::vector<size_t>{1, 3, 5, 7, 9, 11, 13, 15}));
  EXPECT_EQ(uniform_subsample(100, 4), (std::vector<size_t>{12, 37, 62, 87}));
  EXPECT_EQ(uniform_subsample(3, 8), (std::vector<size_t>{0, 1, 2}));
}

TEST(Montage, TilesAreInStepOrderLabelledAndOnlyOfTheAskedFloor) {
  CoordinateMemory memory(capacity(100));
  for (KeyframeId id = 1; id <= 16; ++id) {
    KeyframeRecord k = keyframe(id, 0, id, 0, 0, static_cast<int>(id) * 10);
    k.jpeg = fixtures::thumbnail(160, 120, static_cast<uint8_t>(100 + id));
    ASSERT_FALSE(memory.add_keyframe(std::move(k)));
  }
  ASSERT_FALSE(memory.add_keyframe(keyframe(99, 1, 0, 0, 0)));
  const Montage m = memory.montage(0, 8);
  ASSERT_EQ(m.status, QueryStatus::Ok);
  EXPECT_EQ(m.tiles, (std::vector<KeyframeId>{2, 4, 6, 8, 10, 12, 14, 16}));
  const auto image = decode_image(m.jpeg);
  ASSERT_TRUE(image.has_value()) << image.error();
  EXPECT_EQ(image->width, 4 * 160);
  EXPECT_EQ(image->height, 2 * 120);
  // Tile 6 (row 1, column 1): its label box is black with white strokes, the tile body is its shade.
  auto grey = [&](int x, int y) { return image->at(y, x)[0]; };
  EXPECT_LT(grey(160 + 1, 120 + 1), 40) << "label box";
  EXPECT_GT(grey(160 + 3 + 4, 120 + 3 + 1), 200) << "top bar of the digit 6";
  EXPECT_NEAR(grey(160 + 80, 120 + 60), 112, 12) << "tile body of keyframe 12 (shade 112)";
  // Asking for more than eight gives the configured maximum.
  EXPECT_EQ(memory.montage(0, 20).tiles.size(), 8u);
  EXPECT_EQ(memory.montage(1, 8).tiles, (std::vector<KeyframeId>{99}));
  EXPECT_EQ(memory.montage(3, 8).status, QueryStatus::Empty);
}

TEST(StepContext, ListsTheNearestKeyframesInStepOrder) {
  CoordinateMemory memory(capacity(100));
  KeyframeRecord near = keyframe(1, 0, 1.0, 0.0, 0.0, 30);
  near.visible_objects = {{"sink", 2, 0, 0, 1}, {"sink", 2, 1, 0, 1}, {"chair", 2, 2, 0, 1}};
  ASSERT_FALSE(memory.add_keyframe(std::move(near)));
  ASSERT_FALSE(memory.add_keyframe(keyframe(2, 0, 0.0, 0.0, M_PI / 2, 10)));
  ASSERT_FALSE(memory.add_keyframe(keyframe(3, 0, 50.0, 50.0, 0.0, 20)));
  MemoryConfig two = capacity(100);
  two.retrieval.context_lines = 2;
  CoordinateMemory small(two);
  for (const auto* k : memory.keyframes().on_floor(0)) ASSERT_FALSE(small.add_keyframe(*k));
  const StepContext c = small.step_context(0, 0.0, 0.0);
  ASSERT_EQ(c.status, QueryStatus::Ok);
  EXPECT_EQ(c.text,
            "floor 0: 3 keyframes stored, 2 listed (nearest to (0.0, 0.0))\n"
            "step 10: keyframe 2 at (0.0, 0.0) facing 90 deg\n"
            "step 30: keyframe 1 at (1.0, 0.0) facing 0 deg, sees sink, chair\n");
  EXPECT_EQ(small.step_context(4, 0, 0).status, QueryStatus::Empty);
}

}  // namespace
