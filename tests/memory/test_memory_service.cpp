// MemoryService: episode handling and every query kind answered into a MemoryReply sample.
#include <gtest/gtest.h>

#include <limits>

#include "dds_builders.hpp"
#include "fsnav/memory_store/memory_service.hpp"

namespace {

using namespace fsnav;
using namespace fsnav::memory_store;
using namespace fsnav::memory_store::fixtures;

class Service : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(service.on_episode(*episode_sample("ep-1")).has_value());
    // Views at (0.5, 5.1) and (0.5, 5.2) facing +x over the kitchen [2, 6) × [4, 6) with a sink seen twice.
    for (uint32_t id : {1u, 2u}) {
      ASSERT_FALSE(service.on_keyframe(*keyframe_sample("ep-1", id, 0, 0.5, 5.0 + 0.1 * id, 0.0)));
      auto o = observation_sample("ep-1", id, 0, 2.0, 4.0, 6.0, 6.0, "kitchen");
      set_objects(*o, {{"sink", 4.0, 5.0, 0.9, 0.8f}});
      ASSERT_FALSE(service.on_observation(*o));
    }
  }

  dds::Sample<fsnav_msg_MemoryReply> ask(const dds::Sample<fsnav_msg_MemoryQuery>& query) const {
    dds::Sample<fsnav_msg_MemoryReply> reply;
    service.answer(*query, *reply);
    return reply;
  }

  MemoryService service{small_config()};
};

TEST_F(Service, RetrieveFillsRoomInstancesCoverageAndRankedKeyframes) {
  auto q = query_sample("ep-1", fsnav_msg_MEMORY_RETRIEVE, 0, 4.1, 5.1);
  q->max_items = 1;
  const auto reply = ask(q);
  EXPECT_EQ(reply->status, fsnav_msg_STATUS_OK) << reply->message;
  EXPECT_EQ(reply->rung, fsnav_msg_RUNG_EXACT_FOOTPRINT);
  EXPECT_STREQ(reply->room_estimate, "kitchen");
  EXPECT_NEAR(reply->room_confidence, 1.0f, 1e-6);
  EXPECT_GT(reply->coverage, 0.0f);
  ASSERT_EQ(reply->instances._length, 1u);
  EXPECT_STREQ(reply->instances._buffer[0].category, "sink");
  EXPECT_EQ(reply->instances._buffer[0].count, 2u);
  ASSERT_EQ(reply->keyframes._length, 1u);
  EXPECT_EQ(reply->keyframes._buffer[0].keyframe_id, 1u);  // nearer the query's bearing
  EXPECT_STREQ(reply->keyframes._buffer[0].room_type, "");  // 1.5 m from anything seen
  EXPECT_STREQ(reply->episode_id, "ep-1");
  EXPECT_STREQ(reply->step_context, "");
}

TEST_F(Service, RecallViewReturnsTheJpegAndAClearEmptyForAnUnknownId) {
  const auto reply = ask(query_sample("ep-1", fsnav_msg_MEMORY_RECALL_VIEW, 0, 0, 0, 2));
  EXPECT_EQ(reply->status, fsnav_msg_STATUS_OK);
  EXPECT_EQ(std::vector<uint8_t>(reply->jpeg._buffer, reply->jpeg._buffer + reply->jpeg._length), thumbnail());
  ASSERT_EQ(reply->keyframes._length, 1u);
  EXPECT_NEAR(reply->keyframes._buffer[0].pose.y, 5.2, 1e-9);
  const auto missing = ask(query_sample("ep-1", fsnav_msg_MEMORY_RECALL_VIEW, 0, 0, 0, 77));
  EXPECT_EQ(missing->status, fsnav_msg_STATUS_EMPTY);
  EXPECT_EQ(missing->jpeg._length, 0u);
  EXPECT_NE(std::string(missing->message).find("77"), std::string::npos);
}

TEST_F(Service, MontageListsItsTilesInOrder) {
  const auto reply = ask(query_sample("ep-1", fsnav_msg_MEMORY_MONTAGE, 0));
  EXPECT_EQ(reply->status, fsnav_msg_STATUS_OK);
  ASSERT_EQ(reply->keyframes._length, 2u);
  EXPECT_EQ(reply->keyframes._buffer[0].keyframe_id, 1u);
  EXPECT_EQ(reply->keyframes._buffer[1].keyframe_id, 2u);
  EXPECT_GT(reply->jpeg._length, 0u);
}

TEST_F(Service, FloorSummaryListsRoomsObjectsAndArea) {
  const auto reply = ask(query_sample("ep-1", fsnav_msg_MEMORY_FLOOR_SUMMARY, -1));
  EXPECT_EQ(reply->status, fsnav_msg_STATUS_OK);
  ASSERT_EQ(reply->floors._length, 1u);
  const auto& floor = reply->floors._buffer[0];
  EXPECT_EQ(floor.floor, 0);
  ASSERT_EQ(floor.rooms_seen._length, 1u);
  EXPECT_STREQ(floor.rooms_seen._buffer[0], "kitchen");
  ASSERT_EQ(floor.confirmed_objects._length, 1u);
  EXPECT_NEAR(floor.explored_m2, 8.0f, 1e-4);
}

TEST_F(Service, FloorSummaryCarriesTheFloorsPlaneAndVolumeFromTheMap) {
  auto k = keyframe_sample("ep-1", 3, 0, 0.5, 5.0, 0.0);
  set_depth(*k, 20, 15, std::vector<uint16_t>(20 * 15, 2000));
  ASSERT_FALSE(service.on_keyframe(*k));
  const FloorSummary expected = service.memory().floor_summaries(-1).floors.at(0);
  ASSERT_GT(expected.explored_m3, 0.0);
  const auto reply = ask(query_sample("ep-1", fsnav_msg_MEMORY_FLOOR_SUMMARY, -1));
  ASSERT_EQ(reply->floors._length, 1u);
  EXPECT_FLOAT_EQ(reply->floors._buffer[0].explored_m3, static_cast<float>(expected.explored_m3));
  EXPECT_FLOAT_EQ(reply->floors._buffer[0].plane_z, static_cast<float>(expected.plane_z));
  EXPECT_EQ(reply->floors._buffer[0].stair_openings._length, expected.stair_openings.size());
}

TEST_F(Service, StepContextIsText) {
  const auto reply = ask(query_sample("ep-1", fsnav_msg_MEMORY_STEP_CONTEXT, 0, 0.5, 5.0));
  EXPECT_EQ(reply->status, fsnav_msg_STATUS_OK);
  EXPECT_NE(std::string(reply->step_context).find("step 1: keyframe 1"), std::string::npos) << reply->step_context;
}

TEST_F(Service, QueriesOfAnotherEpisodeOrOfAnUnknownKindAreInvalid) {
  EXPECT_EQ(ask(query_sample("ep-0", fsnav_msg_MEMORY_RETRIEVE, 0, 4, 5))->status, fsnav_msg_STATUS_INVALID);
  auto q = query_sample("ep-1", fsnav_msg_MEMORY_RETRIEVE, 0, 4, 5);
  q->kind = static_cast<fsnav_msg_MemoryQueryKind>(42);
  EXPECT_EQ(ask(q)->status, fsnav_msg_STATUS_INVALID);
  EXPECT_EQ(ask(query_sample("ep-1", fsnav_msg_MEMORY_RETRIEVE, 12, 4, 5))->status, fsnav_msg_STATUS_INVALID);
}

TEST_F(Service, ANewEpisodeResetsEverythingAndTheSameOneDoesNot) {
  EXPECT_FALSE(service.on_episode(*episode_sample("ep-1")).has_value());
  EXPECT_EQ(service.memory().keyframes().total(), 2u);
  const auto reset = service.on_episode(*episode_sample("ep-2", false));
  ASSERT_TRUE(reset.has_value());
  EXPECT_EQ(reset->previous_episode, "ep-1");
  EXPECT_EQ(reset->keyframes, 2u);
  EXPECT_EQ(service.memory().keyframes().total(), 0u);
  EXPECT_EQ(service.memory().grid().cell_count(), 0u);
  EXPECT_FALSE(service.memory().semantic_grid_enabled());
  const auto reply = ask(query_sample("ep-2", fsnav_msg_MEMORY_RETRIEVE, 0, 4.1, 5.1));
  EXPECT_EQ(reply->status, fsnav_msg_STATUS_EMPTY) << reply->message;
  EXPECT_EQ(reply->rung, fsnav_msg_RUNG_EMPTY);
}

// The spec of the episode being written arrives late (another writer): its writes are kept.
// A later run of the same episode id (another evaluation on the same stack) starts afresh.
TEST_F(Service, ALateSpecKeepsTheWritesAndALaterRunOfTheSameIdResets) {
  EXPECT_FALSE(service.on_episode(*episode_sample("ep-1", true, "run-A")).has_value());
  EXPECT_EQ(service.memory().keyframes().total(), 2u);
  EXPECT_FALSE(service.on_episode(*episode_sample("ep-1", true, "run-A")).has_value());
  const auto reset = service.on_episode(*episode_sample("ep-1", true, "run-B"));
  ASSERT_TRUE(reset.has_value());
  EXPECT_EQ(reset->keyframes, 2u);
  EXPECT_EQ(service.memory().keyframes().total(), 0u);
}

// SetUp wrote keyframes 1, 2 and the observations of steps 1, 2.
TEST_F(Service, AQueryOfAStepWaitsForThatStepsObservationAndTheKeyframeItNames) {
  auto q = query_sample("ep-1", fsnav_msg_MEMORY_RETRIEVE, 0, 4.1, 5.1);
  q->step = 2;
  EXPECT_TRUE(service.writes_arrived_for(*q));
  q->step = 3;
  EXPECT_FALSE(service.writes_arrived_for(*q)) << "no observation of step 3 yet";
  ASSERT_FALSE(service.on_observation(*observation_sample("ep-1", 3, 0, 2.0, 4.0, 3.0, 5.0, "kitchen")));
  EXPECT_FALSE(service.writes_arrived_for(*q)) << "the observation names keyframe 3, which is not in";
  ASSERT_FALSE(service.on_keyframe(*keyframe_sample("ep-1", 3, 0, 0.5, 5.3, 0.0)));
  EXPECT_TRUE(service.writes_arrived_for(*q));
  q->step = -1;
  EXPECT_TRUE(service.writes_arrived_for(*q)) << "a negative step waits for nothing";
}

TEST_F(Service, ARejectedWriteOfTheStepCountsAsArrivedButItsKeyframeIdIsNotAwaited) {
  auto broken = observation_sample("ep-1", 99, 0, 2.0, 4.0, 3.0, 5.0, "kitchen");
  broken->step = 4;
  broken->pose.x = std::numeric_limits<double>::quiet_NaN();
  ASSERT_TRUE(service.on_observation(*broken));
  auto q = query_sample("ep-1", fsnav_msg_MEMORY_RETRIEVE, 0, 4.1, 5.1);
  q->step = 4;
  EXPECT_TRUE(service.writes_arrived_for(*q));
}

TEST_F(Service, AQueryOfAnotherEpisodeWaitsAndANewEpisodeStartsFromNothing) {
  auto q = query_sample("ep-2", fsnav_msg_MEMORY_RETRIEVE, 0, 4.1, 5.1);
  q->step = 0;
  EXPECT_FALSE(service.writes_arrived_for(*q)) << "the memory does not hold ep-2 yet";
  ASSERT_TRUE(service.on_episode(*episode_sample("ep-2")).has_value());
  EXPECT_FALSE(service.writes_arrived_for(*q)) << "nothing of ep-2 written yet";
  ASSERT_FALSE(service.on_observation(*observation_sample("ep-2", 0, 0, 2.0, 4.0, 3.0, 5.0, "kitchen")));
  EXPECT_TRUE(service.writes_arrived_for(*q));
}

}  // namespace
