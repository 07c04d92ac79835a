// Every IDL type survives a write/take, field by field: in one process and through a second process.
#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

#include "fsnav/common/dds/borrowed_sequence.hpp"
#include "fsnav/common/dds/reader.hpp"
#include "fsnav/common/dds/writer.hpp"
#include "msg_visit.hpp"
#include "peer.hpp"
#include "test_topics.hpp"

namespace {

using namespace std::chrono_literals;

// The same list as FSNAV_FOR_EACH_MESSAGE, as GoogleTest type parameters.
using AllMessages = ::testing::Types<fsnav_msg_EpisodeSpec, fsnav_msg_Observation, fsnav_msg_PerceptionFrame,
                                     fsnav_msg_Action, fsnav_msg_Clock, fsnav_msg_Keyframe,
                                     fsnav_msg_SemanticObservation, fsnav_msg_MemoryQuery, fsnav_msg_MemoryReply,
                                     fsnav_msg_GateRequest, fsnav_msg_GateReply, fsnav_msg_Trigger, fsnav_msg_Command,
                                     fsnav_msg_EpisodeResult, fsnav_msg_StepTrace, fsnav_msg_OracleQuery,
                                     fsnav_msg_OracleReply>;

template <class T>
class RoundTrip : public ::testing::Test {};
TYPED_TEST_SUITE(RoundTrip, AllMessages);

// Writes until the sample comes back: matching is not symmetric in time, so the far side's
// writer may not know our reader yet when ours already sees it, and a volatile sample
// written before that is never delivered. Every copy is identical, so any one will do.
template <class T>
std::vector<fsnav::dds::Received<T>> write_until_back(fsnav::dds::Writer<T>& writer, fsnav::dds::Reader<T>& reader,
                                                      const fsnav::dds::Sample<T>& sent) {
  std::vector<fsnav::dds::Received<T>> received;
  for (int attempt = 0; attempt < 20 && received.empty(); ++attempt) {
    writer.write(sent);
    if (reader.wait(500ms)) received = reader.take(1);
  }
  return received;
}

template <class T>
void expect_round_trip(fsnav::dds::Writer<T>& writer, fsnav::dds::Reader<T>& reader) {
  fsnav::dds::Sample<T> sent;
  fsnav_test::fill(*sent);
  auto received = write_until_back(writer, reader, sent);
  ASSERT_FALSE(received.empty()) << "no sample came back";
  fsnav_test::expect_equal(*sent, *received[0].data);
}

// A writer to and a reader from an echo peer in another process (domain 12).
template <class T>
struct EchoLink {
  fsnav::Process peer = fsnav_test::start_peer(12, "echo");
  fsnav::dds::Participant participant{12, "test"};
  fsnav::dds::Writer<T> writer{participant, fsnav_test::echo_topic<T>("to")};
  fsnav::dds::Reader<T> reader{participant, fsnav_test::echo_topic<T>("from")};
  bool matched() { return writer.wait_for_readers(1, 10000ms) && reader.wait_for_writers(1, 10000ms); }
};

TYPED_TEST(RoundTrip, InOneProcess) {
  using T = TypeParam;
  fsnav::dds::Participant participant(11, "test");
  fsnav::dds::Writer<T> writer(participant, fsnav_test::echo_topic<T>("to"));
  fsnav::dds::Reader<T> reader(participant, fsnav_test::echo_topic<T>("to"));
  ASSERT_TRUE(writer.wait_for_readers(1, 5000ms));
  expect_round_trip(writer, reader);
}

TYPED_TEST(RoundTrip, ThroughAnotherProcess) {
  EchoLink<TypeParam> link;
  ASSERT_TRUE(link.matched()) << "peer did not match";
  expect_round_trip(link.writer, link.reader);
}

TEST(RoundTrip, FillerTouchesEveryField) {
  // Guards the visitor itself: a filled sample differs from a zeroed one in every listed field.
  fsnav::dds::Sample<fsnav_msg_Observation> filled;
  fsnav_test::fill(*filled);
  EXPECT_STRNE(filled->episode_id, "");
  EXPECT_EQ(filled->rgb._length, 3u);
  EXPECT_EQ(filled->depth_mm._length, 3u);
  EXPECT_NE(filled->camera.tilt_rad, 0.0f);
}

// A sample whose sequences borrow the caller's buffers (dds::borrow_sequence, as the sim
// sends its frames): it arrives intact through another process, and dropping the sample
// leaves the buffers to their owner (freeing them too would abort on the vectors' own free).
TEST(RoundTripBorrowed, SequencesArriveAndStayTheOwners) {
  std::vector<uint16_t> depth(640 * 480);
  for (size_t i = 0; i < depth.size(); ++i) depth[i] = static_cast<uint16_t>(i * 7);
  std::vector<uint8_t> rgb(50000);
  for (size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<uint8_t>(i ^ (i >> 8));
  EchoLink<fsnav_msg_Observation> link;
  ASSERT_TRUE(link.matched()) << "peer did not match";
  std::vector<fsnav::dds::Received<fsnav_msg_Observation>> received;
  {
    fsnav::dds::Sample<fsnav_msg_Observation> sent;
    fsnav::dds::assign_sequence(sent->depth_mm, std::vector<uint16_t>{1, 2, 3});  // replaced: freed, not leaked
    fsnav::dds::borrow_sequence(sent->depth_mm, depth.data(), depth.size());
    fsnav::dds::borrow_sequence(sent->rgb, rgb.data(), rgb.size());
    EXPECT_EQ(sent->depth_mm._buffer, depth.data());
    received = write_until_back(link.writer, link.reader, sent);
  }
  ASSERT_FALSE(received.empty()) << "no sample came back";
  const fsnav_msg_Observation& got = *received[0].data;
  ASSERT_EQ(got.depth_mm._length, depth.size());
  ASSERT_EQ(got.rgb._length, rgb.size());
  EXPECT_TRUE(std::equal(depth.begin(), depth.end(), got.depth_mm._buffer));
  EXPECT_TRUE(std::equal(rgb.begin(), rgb.end(), got.rgb._buffer));
  EXPECT_EQ(depth[12345], static_cast<uint16_t>(12345 * 7));  // the owner's data, untouched
}

}  // namespace
