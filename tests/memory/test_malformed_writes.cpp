// Every kind of malformed write is rejected whole, counted by reason, and leaves the memory
// as it was.
#include <gtest/gtest.h>

#include <limits>

#include "dds_builders.hpp"
#include "fsnav/memory_store/memory_service.hpp"

namespace {

using namespace fsnav;
using namespace fsnav::memory_store;
using namespace fsnav::memory_store::fixtures;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
const std::string kEpisode = "ep-1";

class MalformedWrites : public ::testing::Test {
 protected:
  void SetUp() override {
    service.on_episode(*episode_sample(kEpisode));
    ASSERT_FALSE(service.on_keyframe(*keyframe_sample(kEpisode, 1, 0, 1.0, 1.0, 0.0)));
    ASSERT_FALSE(service.on_observation(*observation_sample(kEpisode, 1, 0, 0.0, 0.0, 2.0, 2.0, "kitchen")));
    bytes_before = service.memory().approximate_bytes();
  }

  void expect_rejected_keyframe(dds::Sample<fsnav_msg_Keyframe> k, RejectReason reason) {
    const WriteOutcome outcome = service.on_keyframe(*k);
    ASSERT_TRUE(outcome.has_value());
    EXPECT_EQ(outcome->reason, reason) << to_string(outcome->reason) << ": " << outcome->detail;
    EXPECT_FALSE(outcome->detail.empty());
    expect_unchanged(reason);
  }

  void expect_rejected_observation(dds::Sample<fsnav_msg_SemanticObservation> o, RejectReason reason) {
    const WriteOutcome outcome = service.on_observation(*o);
    ASSERT_TRUE(outcome.has_value());
    EXPECT_EQ(outcome->reason, reason) << to_string(outcome->reason) << ": " << outcome->detail;
    expect_unchanged(reason);
  }

  void expect_unchanged(RejectReason reason) {
    EXPECT_EQ(service.rejected(reason), 1u);
    EXPECT_EQ(service.rejected_total(), 1u);
    EXPECT_EQ(service.memory().keyframes().total(), 1u);
    EXPECT_EQ(service.memory().approximate_bytes(), bytes_before);
    const Retrieval r = service.memory().retrieve(RetrievalQuery{0, 1.0, 1.0, 0, 0});
    EXPECT_EQ(r.room.room_type, "kitchen");
    EXPECT_NEAR(r.room.confidence, 1.0, 1e-6);
  }

  MemoryService service{small_config()};
  size_t bytes_before = 0;
};

TEST_F(MalformedWrites, KeyframeWithNaNPose) {
  expect_rejected_keyframe(keyframe_sample(kEpisode, 2, 0, kNaN, 1.0, 0.0), RejectReason::NonFinitePose);
}

TEST_F(MalformedWrites, KeyframeWithInfiniteYaw) {
  expect_rejected_keyframe(keyframe_sample(kEpisode, 2, 0, 1.0, 1.0, std::numeric_limits<double>::infinity()),
                           RejectReason::NonFinitePose);
}

TEST_F(MalformedWrites, KeyframeOnNegativeFloor) {
  expect_rejected_keyframe(keyframe_sample(kEpisode, 2, -1, 1.0, 1.0, 0.0), RejectReason::BadFloor);
}

TEST_F(MalformedWrites, KeyframeOnUnknownFloor) {
  expect_rejected_keyframe(keyframe_sample(kEpisode, 2, 8, 1.0, 1.0, 0.0), RejectReason::BadFloor);
}

TEST_F(MalformedWrites, KeyframeWithOversizedImageBytes) {
  auto k = keyframe_sample(kEpisode, 2, 0, 1.0, 1.0, 0.0);
  dds::assign_sequence(k->jpeg, std::vector<uint8_t>(40000, 0xFF));
  expect_rejected_keyframe(std::move(k), RejectReason::OversizedImage);
}

TEST_F(MalformedWrites, KeyframeWithOversizedImageDimensions) {
  auto k = keyframe_sample(kEpisode, 2, 0, 1.0, 1.0, 0.0);
  dds::assign_sequence(k->jpeg, thumbnail(640, 480, 0));  // small in bytes, too large in pixels
  expect_rejected_keyframe(std::move(k), RejectReason::OversizedImage);
}

TEST_F(MalformedWrites, KeyframeWithUndecodableOrMissingImage) {
  auto k = keyframe_sample(kEpisode, 2, 0, 1.0, 1.0, 0.0);
  dds::assign_sequence(k->jpeg, std::vector<uint8_t>{0xFF, 0xD8, 0x00, 0x01});
  expect_rejected_keyframe(std::move(k), RejectReason::UndecodableImage);
  auto empty = keyframe_sample(kEpisode, 3, 0, 1.0, 1.0, 0.0);
  dds::assign_sequence(empty->jpeg, std::vector<uint8_t>{});
  EXPECT_EQ(service.on_keyframe(*empty)->reason, RejectReason::UndecodableImage);
}

TEST_F(MalformedWrites, KeyframeWithUnknownCategory) {
  auto k = keyframe_sample(kEpisode, 2, 0, 1.0, 1.0, 0.0);
  dds::resize_sequence(k->visible_objects, 1);
  dds::assign(k->visible_objects._buffer[0].category, "spaceship");
  expect_rejected_keyframe(std::move(k), RejectReason::UnknownCategory);
}

TEST_F(MalformedWrites, KeyframeWithoutIdOrWithADuplicateId) {
  expect_rejected_keyframe(keyframe_sample(kEpisode, 0, 0, 1.0, 1.0, 0.0), RejectReason::MissingKeyframeId);
  EXPECT_EQ(service.on_keyframe(*keyframe_sample(kEpisode, 1, 0, 5.0, 5.0, 0.0))->reason,
            RejectReason::DuplicateKeyframe);
}

TEST_F(MalformedWrites, KeyframeWithImpossibleFieldOfView) {
  auto k = keyframe_sample(kEpisode, 2, 0, 1.0, 1.0, 0.0);
  k->hfov_rad = 0.0f;
  expect_rejected_keyframe(std::move(k), RejectReason::BadFieldOfView);
}

// Depth: 0 is "no return"; uint16 millimetres cannot be NaN or negative, so what is left to
// break is the size, the intrinsics and values beyond map3d.max_depth_m.
TEST_F(MalformedWrites, KeyframeWhoseDepthDoesNotMatchItsSize) {
  auto k = keyframe_sample(kEpisode, 2, 0, 1.0, 1.0, 0.0);
  set_depth(*k, 20, 15, std::vector<uint16_t>(299, 1000));
  expect_rejected_keyframe(std::move(k), RejectReason::MalformedDepth);
}

TEST_F(MalformedWrites, KeyframeWhoseDepthIsLargerThanTheBound) {
  auto k = keyframe_sample(kEpisode, 2, 0, 1.0, 1.0, 0.0);
  set_depth(*k, 96, 50, std::vector<uint16_t>(96 * 50, 1000));  // 4800 values, but wider than 80
  expect_rejected_keyframe(std::move(k), RejectReason::MalformedDepth);
}

TEST_F(MalformedWrites, KeyframeWithADepthValueBeyondTheRange) {
  auto k = keyframe_sample(kEpisode, 2, 0, 1.0, 1.0, 0.0);
  std::vector<uint16_t> values(20 * 15, 1000);
  values[17] = 65535;  // 65.5 m: above max_depth_m (10 m)
  set_depth(*k, 20, 15, values);
  expect_rejected_keyframe(std::move(k), RejectReason::MalformedDepth);
}

TEST_F(MalformedWrites, KeyframeWithNaNDepthIntrinsics) {
  auto k = keyframe_sample(kEpisode, 2, 0, 1.0, 1.0, 0.0);
  set_depth(*k, 20, 15, std::vector<uint16_t>(20 * 15, 1000));
  k->depth.fx = std::numeric_limits<float>::quiet_NaN();
  expect_rejected_keyframe(std::move(k), RejectReason::MalformedDepth);
}

TEST_F(MalformedWrites, KeyframeWithAWellFormedDepthIsAcceptedAndReachesTheMap) {
  auto k = keyframe_sample(kEpisode, 2, 0, 1.0, 1.0, 0.0);
  std::vector<uint16_t> values(20 * 15, 2000);
  values[0] = 0;  // no return
  set_depth(*k, 20, 15, values);
  EXPECT_FALSE(service.on_keyframe(*k));
  EXPECT_EQ(service.rejected_total(), 0u);
  EXPECT_FALSE(service.memory().map().occupied_voxels().empty());
}

TEST_F(MalformedWrites, WriteOfAnotherEpisode) {
  expect_rejected_keyframe(keyframe_sample("ep-0", 2, 0, 1.0, 1.0, 0.0), RejectReason::WrongEpisode);
}

// The last writes of an episode can arrive after the next episode's spec (other topics). They
// are dropped as late, told apart from writes of an episode the memory never held.
TEST(EpisodeSwitch, LateWritesOfTheEpisodeThatEndedAreDroppedAsLate) {
  MemoryService service{small_config()};
  service.on_episode(*episode_sample("ep-0"));
  ASSERT_FALSE(service.on_keyframe(*keyframe_sample("ep-0", 1, 0, 1.0, 1.0, 0.0)));
  service.on_episode(*episode_sample("ep-1"));
  EXPECT_EQ(service.on_keyframe(*keyframe_sample("ep-0", 2, 0, 1.0, 1.0, 0.0))->reason, RejectReason::PreviousEpisode);
  EXPECT_EQ(service.on_observation(*observation_sample("ep-0", 2, 0, 0.0, 0.0, 2.0, 2.0, "kitchen"))->reason,
            RejectReason::PreviousEpisode);
  EXPECT_EQ(service.memory().keyframes().total(), 0u) << "nothing of ep-0 lands in ep-1's memory";
  EXPECT_EQ(service.rejected(RejectReason::PreviousEpisode), 2u);
  EXPECT_EQ(service.on_keyframe(*keyframe_sample("ep-7", 3, 0, 1.0, 1.0, 0.0))->reason, RejectReason::WrongEpisode);
}

TEST_F(MalformedWrites, ObservationWithNaNPose) {
  auto o = observation_sample(kEpisode, 2, 0, 0.0, 0.0, 2.0, 2.0, "bedroom");
  o->pose.yaw = kNaN;
  expect_rejected_observation(std::move(o), RejectReason::NonFinitePose);
}

TEST_F(MalformedWrites, ObservationOnUnknownFloor) {
  expect_rejected_observation(observation_sample(kEpisode, 2, 99, 0.0, 0.0, 2.0, 2.0, "bedroom"),
                              RejectReason::BadFloor);
}

TEST_F(MalformedWrites, ObservationWithCellsOutOfRange) {
  auto o = observation_sample(kEpisode, 2, 0, 0.0, 0.0, 2.0, 2.0, "bedroom");
  o->footprint._buffer[o->footprint._length - 1] = fsnav_msg_CellIndex{-3, 5};
  expect_rejected_observation(std::move(o), RejectReason::CellOutOfRange);
  auto far = observation_sample(kEpisode, 2, 0, 0.0, 0.0, 2.0, 2.0, "bedroom");
  far->footprint._buffer[0] = fsnav_msg_CellIndex{5, 4096};
  EXPECT_EQ(service.on_observation(*far)->reason, RejectReason::CellOutOfRange);
}

TEST_F(MalformedWrites, ObservationWithTooLargeAFootprint) {
  // 12 m × 12 m = 57 600 cells, over the 40 000 a view can cover.
  expect_rejected_observation(observation_sample(kEpisode, 2, 0, 0.0, 0.0, 12.0, 12.0, "bedroom"),
                              RejectReason::FootprintTooLarge);
}

TEST_F(MalformedWrites, ObservationWithABrokenGridTransform) {
  auto o = observation_sample(kEpisode, 2, 0, 0.0, 0.0, 2.0, 2.0, "bedroom");
  o->grid_resolution_m = 0.0;
  expect_rejected_observation(std::move(o), RejectReason::BadGrid);
}

TEST_F(MalformedWrites, ObservationWithUnknownRoomType) {
  expect_rejected_observation(observation_sample(kEpisode, 2, 0, 0.0, 0.0, 2.0, 2.0, "throne_room"),
                              RejectReason::UnknownRoomType);
}

TEST_F(MalformedWrites, ObservationWithAnOutOfRangeProbability) {
  auto o = observation_sample(kEpisode, 2, 0, 0.0, 0.0, 2.0, 2.0, "bedroom");
  o->room_probabilities._buffer[0].probability = 7.0f;
  expect_rejected_observation(std::move(o), RejectReason::BadProbability);
}

TEST_F(MalformedWrites, ObservationWithUnknownObjectCategoryOrNaNPosition) {
  auto o = observation_sample(kEpisode, 2, 0, 0.0, 0.0, 2.0, 2.0, "bedroom");
  set_objects(*o, {{"chair", 1, 1, 0, 1}, {"unicorn", 1, 1, 0, 1}});
  expect_rejected_observation(std::move(o), RejectReason::UnknownCategory);
  auto nan = observation_sample(kEpisode, 2, 0, 0.0, 0.0, 2.0, 2.0, "bedroom");
  set_objects(*nan, {{"chair", kNaN, 1, 0, 1}});
  EXPECT_EQ(service.on_observation(*nan)->reason, RejectReason::NonFinitePose);
}

}  // namespace
