// The semantic grid through CoordinateMemory: votes, instances, coverage, floors.
#include <gtest/gtest.h>

#include "memory_fixtures.hpp"

namespace {

using namespace fsnav;
using namespace fsnav::memory_store;
using fixtures::observation;
using fixtures::square;
using fixtures::test_grid;

RetrievalQuery at(double x, double y, int floor = 0) { return RetrievalQuery{floor, x, y, kNoKeyframe, 0}; }

TEST(SemanticGrid, VotesAccumulateAndATransientMisclassificationIsOutvoted) {
  CoordinateMemory memory(fixtures::small_config());
  const auto room = square(test_grid(), 0.0, 0.0, 2.0, 2.0);
  for (int i = 0; i < 4; ++i) {
    ASSERT_FALSE(memory.add_observation(observation(0, 0, room, {{"kitchen", 0.7f}, {"bedroom", 0.3f}})));
  }
  // One confident wrong frame: on its own it would win, accumulated it cannot.
  ASSERT_FALSE(memory.add_observation(observation(0, 0, room, {{"bedroom", 0.95f}, {"kitchen", 0.05f}})));
  const Retrieval r = memory.retrieve(at(1.0, 1.0));
  EXPECT_EQ(r.room.room_type, "kitchen");
  // kitchen 2.85 of 5.0 votes.
  EXPECT_NEAR(r.room.confidence, 2.85 / 5.0, 1e-5);

  // A run of bedroom frames does overturn it: votes are accumulated, not frozen.
  for (int i = 0; i < 4; ++i) ASSERT_FALSE(memory.add_observation(observation(0, 0, room, {{"bedroom", 0.9f}})));
  EXPECT_EQ(memory.retrieve(at(1.0, 1.0)).room.room_type, "bedroom");
}

TEST(SemanticGrid, RoomEstimateFallsBackToTheNeighbourhoodWhenTheCellHasNoVotes) {
  CoordinateMemory memory(fixtures::small_config());
  ASSERT_FALSE(memory.add_observation(observation(0, 0, square(test_grid(), 0.0, 0.0, 0.4, 0.4), {{"hallway", 1}})));
  EXPECT_EQ(memory.retrieve(at(0.2, 0.2)).room.room_type, "hallway");
  EXPECT_EQ(memory.retrieve(at(1.0, 0.2)).room.room_type, "hallway");  // 0.8 m away, inside room_radius 1.2 m
  EXPECT_EQ(memory.retrieve(at(3.0, 0.2)).room.room_type, "");         // out of reach
}

TEST(SemanticGrid, AnInstanceIsConfirmedAtTwoSightings) {
  CoordinateMemory memory(fixtures::small_config());
  const auto seen = square(test_grid(), 0.0, 0.0, 2.0, 2.0);
  ASSERT_FALSE(memory.add_observation(observation(0, 1, seen, {}, {{"sink", 1.0, 1.0, 0.8, 0.9f}})));
  EXPECT_TRUE(memory.retrieve(at(1.0, 1.0)).instances.empty()) << "one sighting is not retrievable";
  EXPECT_TRUE(memory.floor_summaries(0).floors.at(0).confirmed_objects.empty());

  // The second sighting is 0.2 m off (pose jitter): merged, not a new instance.
  ASSERT_FALSE(memory.add_observation(observation(0, 2, seen, {}, {{"sink", 1.2, 1.0, 0.8, 0.9f}})));
  const Retrieval r = memory.retrieve(at(1.0, 1.0));
  ASSERT_EQ(r.instances.size(), 1u);
  EXPECT_EQ(r.instances[0].category, "sink");
  EXPECT_EQ(r.instances[0].count, 2u);
  EXPECT_NEAR(r.instances[0].x, 1.1, 1e-9);
  EXPECT_EQ(r.instances[0].supports, (std::vector<KeyframeId>{1, 2}));
  EXPECT_EQ(memory.floor_summaries(0).floors.at(0).confirmed_objects.size(), 1u);
}

TEST(SemanticGrid, InstancesMergeOnlyBySameClassAndDistance) {
  CoordinateMemory memory(fixtures::small_config());
  const auto seen = square(test_grid(), 0.0, 0.0, 4.0, 4.0);
  // A chair twice at the sink's spot and a sink 1.5 m further: three instances, one confirmed.
  ASSERT_FALSE(memory.add_observation(observation(0, 1, seen, {}, {{"sink", 1.0, 1.0, 0, 1}, {"chair", 1.0, 1.0, 0, 1}})));
  ASSERT_FALSE(memory.add_observation(observation(0, 2, seen, {}, {{"sink", 2.5, 1.0, 0, 1}, {"chair", 1.1, 1.0, 0, 1}})));
  const Retrieval r = memory.retrieve(at(1.0, 1.0));
  ASSERT_EQ(r.instances.size(), 1u);
  EXPECT_EQ(r.instances[0].category, "chair");
}

TEST(SemanticGrid, CoverageIsTheObservedFractionOfTheNeighbourhood) {
  CoordinateMemory memory(fixtures::small_config());
  EXPECT_FLOAT_EQ(memory.retrieve(at(10.0, 10.0)).coverage, 0.0f);
  // Everything within 4 m of (10, 10) is seen: coverage of the 2 m neighbourhood is 1.
  ASSERT_FALSE(memory.add_observation(observation(0, 0, square(test_grid(), 6.0, 6.0, 14.0, 14.0), {{"kitchen", 1}})));
  EXPECT_FLOAT_EQ(memory.retrieve(at(10.0, 10.0)).coverage, 1.0f);
  // At the square's edge about half of the neighbourhood is seen.
  const float edge = memory.retrieve(at(14.0, 10.0)).coverage;
  EXPECT_GT(edge, 0.35f);
  EXPECT_LT(edge, 0.65f);
}

TEST(SemanticGrid, ExploredAreaCountsOccupancyCellsOnce) {
  CoordinateMemory memory(fixtures::small_config());
  const auto room = square(test_grid(), 0.0, 0.0, 2.0, 3.0);  // 6 m²
  ASSERT_FALSE(memory.add_observation(observation(0, 0, room, {{"bedroom", 1}})));
  ASSERT_FALSE(memory.add_observation(observation(0, 0, room, {{"bedroom", 1}})));
  const auto summary = memory.floor_summaries(0);
  ASSERT_EQ(summary.floors.size(), 1u);
  EXPECT_NEAR(summary.floors[0].explored_m2, 6.0, 1e-9);
  EXPECT_EQ(summary.floors[0].rooms_seen, (std::vector<std::string>{"bedroom"}));
}

TEST(SemanticGrid, FloorsAreSeparateAndAnUnseenFloorAnswersAClearEmpty) {
  CoordinateMemory memory(fixtures::small_config());
  const auto room = square(test_grid(), 0.0, 0.0, 2.0, 2.0);
  ASSERT_FALSE(memory.add_observation(observation(0, 0, room, {{"kitchen", 1}})));
  ASSERT_FALSE(memory.add_observation(observation(1, 0, room, {{"bedroom", 1}})));
  EXPECT_EQ(memory.retrieve(at(1.0, 1.0, 0)).room.room_type, "kitchen");
  EXPECT_EQ(memory.retrieve(at(1.0, 1.0, 1)).room.room_type, "bedroom");

  const Retrieval unseen = memory.retrieve(at(1.0, 1.0, 2));
  EXPECT_EQ(unseen.status, QueryStatus::Empty);
  EXPECT_EQ(unseen.rung, RecallRung::Empty);
  EXPECT_TRUE(unseen.keyframes.empty());
  EXPECT_NE(unseen.message.find("floor 2 not seen"), std::string::npos) << unseen.message;
  EXPECT_EQ(memory.floor_summaries(2).status, QueryStatus::Empty);
  EXPECT_EQ(memory.floor_summaries(-1).floors.size(), 2u);
}

TEST(SemanticGrid, AGridWhoseOriginMovedStillLandsInTheSameCells) {
  CoordinateMemory memory(fixtures::small_config());
  ASSERT_FALSE(memory.add_observation(observation(0, 0, square(test_grid(), 0.0, 0.0, 2.0, 2.0), {{"kitchen", 1}})));
  // The base's grid grew towards -x by 3.2 m: same world square, different indices.
  ObservationRecord shifted = observation(0, 0, {}, {{"kitchen", 1}});
  shifted.grid = GridTransform{-3.2, 0.0, 0.05};
  shifted.footprint = square(shifted.grid, 0.0, 0.0, 2.0, 2.0);
  ASSERT_FALSE(memory.add_observation(shifted));
  EXPECT_NEAR(memory.floor_summaries(0).floors.at(0).explored_m2, 4.0, 1e-9);
  EXPECT_NEAR(memory.retrieve(at(1.0, 1.0)).room.confidence, 1.0, 1e-6);
}

}  // namespace
