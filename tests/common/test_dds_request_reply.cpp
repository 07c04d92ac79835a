// Request/reply: answered calls, a timeout within the deadline when nobody answers,
// and an early error when the replier dies mid-request.
#include <gtest/gtest.h>

#include <csignal>
#include <fstream>
#include <iterator>
#include <string>

#include "fsnav/common/dds/request_reply.hpp"
#include "peer.hpp"
#include "support/temp_dir.hpp"
#include "test_topics.hpp"

namespace {

using namespace std::chrono_literals;
using Requester = fsnav::dds::Requester<fsnav_msg_MemoryQuery, fsnav_msg_MemoryReply>;
using Clock = std::chrono::steady_clock;

// True once the silent replier printed that it took request `id` (within 10 s).
bool took(const std::string& out_file, const std::string& id) {
  return fsnav_test::eventually(
      [&] {
        std::ifstream in(out_file);
        const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
        return text.find("took " + id + "\n") != std::string::npos;
      },
      10000ms);
}

bool wait_for_replier(Requester& requester) {
  return fsnav_test::eventually([&] { return requester.replier_present(); }, 10000ms);
}

TEST(RequestReply, ReplyReachesOnlyItsRequester) {
  fsnav::Process peer = fsnav_test::start_peer(16, "replier");
  fsnav::dds::Participant participant(16, "test");
  Requester alice(participant, fsnav_test::kTestRequest, fsnav_test::kTestReply, "alice");
  Requester bob(participant, fsnav_test::kTestRequest, fsnav_test::kTestReply, "bob");
  ASSERT_TRUE(wait_for_replier(alice));
  ASSERT_TRUE(wait_for_replier(bob));

  fsnav::dds::Sample<fsnav_msg_MemoryQuery> request;
  const std::string bob_id = bob.send(*request);
  auto reply = alice.call(*request, 5000ms);
  ASSERT_TRUE(reply) << fsnav::dds::to_string(reply.error());
  EXPECT_STREQ((*reply)->requester, "alice");
  EXPECT_EQ(std::string((*reply)->step_context), std::string("reply to ") + (*reply)->request_id);

  auto bobs = bob.wait_reply(bob_id, Clock::now() + 5000ms);
  ASSERT_TRUE(bobs);
  EXPECT_STREQ((*bobs)->request_id, bob_id.c_str());
}

TEST(RequestReply, NoReplierIsReportedAtOnce) {
  // A domain of its own: the silent replier of the next test would be a replier here.
  fsnav::dds::Participant participant(30, "test");
  Requester requester(participant, fsnav_test::kTestRequest, fsnav_test::kTestReply, "lonely");
  fsnav::dds::Sample<fsnav_msg_MemoryQuery> request;
  auto reply = requester.call(*request, 5000ms);
  ASSERT_FALSE(reply);
  EXPECT_EQ(reply.error(), fsnav::dds::RequestError::NoReplier);
}

TEST(RequestReply, SilentReplierTimesOutWithinTheDeadline) {
  fsnav::Process peer = fsnav_test::start_peer(14, "silent-replier");
  fsnav::dds::Participant participant(14, "test");
  Requester requester(participant, fsnav_test::kTestRequest, fsnav_test::kTestReply, "patient");
  ASSERT_TRUE(wait_for_replier(requester));
  fsnav::dds::Sample<fsnav_msg_MemoryQuery> request;
  const auto start = Clock::now();
  auto reply = requester.call(*request, 300ms);
  const auto elapsed = Clock::now() - start;
  ASSERT_FALSE(reply);
  EXPECT_EQ(reply.error(), fsnav::dds::RequestError::Timeout);
  EXPECT_GE(elapsed, 300ms);
  EXPECT_LT(elapsed, 300ms + 2000ms);  // returns at its deadline, not at some later event (slack: a loaded machine)
}

TEST(RequestReply, ReplierKilledMidRequestIsReportedBeforeTheDeadline) {
  const fsnav::testing::TempDir dir("silent-replier");
  fsnav::Process peer = fsnav_test::start_peer(15, "silent-replier", dir.file("out"));
  fsnav::dds::Participant participant(15, "test");
  Requester requester(participant, fsnav_test::kTestRequest, fsnav_test::kTestReply, "abandoned");
  ASSERT_TRUE(wait_for_replier(requester));
  fsnav::dds::Sample<fsnav_msg_MemoryQuery> request;
  const std::string id = requester.send(*request);
  ASSERT_TRUE(took(dir.file("out"), id)) << "the replier never took the request";
  peer.signal(SIGKILL);
  const auto start = Clock::now();
  auto reply = requester.wait_reply(id, start + 20000ms);
  ASSERT_FALSE(reply);
  EXPECT_EQ(reply.error(), fsnav::dds::RequestError::ReplierLost);
  // Two leases, plus slack for a loaded machine: far inside the 20 s deadline.
  EXPECT_LE(Clock::now() - start, 2 * std::chrono::nanoseconds(fsnav::dds::kLivelinessLease) + 3000ms);
}

// A supervisor restarts a killed replier faster than its lease runs out: the new one never
// got the request, so the wait must still end as ReplierLost, not run into its deadline.
TEST(RequestReply, ReplierRestartedBeforeTheLeaseEndsIsStillReportedLost) {
  const fsnav::testing::TempDir dir("silent-replier");
  fsnav::dds::Participant participant(20, "test");
  fsnav::Process first = fsnav_test::start_peer(20, "silent-replier", dir.file("out"));
  Requester requester(participant, fsnav_test::kTestRequest, fsnav_test::kTestReply, "restarted");
  ASSERT_TRUE(wait_for_replier(requester));
  fsnav::dds::Sample<fsnav_msg_MemoryQuery> request;
  const std::string id = requester.send(*request);
  ASSERT_TRUE(took(dir.file("out"), id)) << "the replier never took the request";
  first.signal(SIGKILL);
  fsnav::Process second = fsnav_test::start_peer(20, "silent-replier");
  const auto start = Clock::now();
  auto reply = requester.wait_reply(id, start + 20000ms);
  ASSERT_FALSE(reply);
  EXPECT_EQ(reply.error(), fsnav::dds::RequestError::ReplierLost);
  // Two leases, plus slack for a loaded machine: far inside the 20 s deadline.
  EXPECT_LE(Clock::now() - start, 2 * std::chrono::nanoseconds(fsnav::dds::kLivelinessLease) + 3000ms);
  EXPECT_TRUE(wait_for_replier(requester)) << "the restarted replier serves the next request";
}

}  // namespace

namespace {

// A replier stalled past its lease (a starved process on a loaded machine: its liveliness is
// lost though it never died) must still be asked once it runs again. Its reply writer regains
// liveliness only by writing, and it writes only when asked: a requester that waited for a
// live writer before sending never asked again, and the deliberator's every later memory query
// failed as "no replier" for the rest of the run.
TEST(RequestReply, AReplierThatOutlivedAStallPastItsLeaseIsAskedAgain) {
  fsnav::Process peer = fsnav_test::start_peer(22, "replier");
  fsnav::dds::Participant participant(22, "test");
  Requester requester(participant, fsnav_test::kTestRequest, fsnav_test::kTestReply, "stalled");
  ASSERT_TRUE(wait_for_replier(requester));
  fsnav::dds::Sample<fsnav_msg_MemoryQuery> request;
  ASSERT_TRUE(requester.call(*request, 5000ms));
  peer.signal(SIGSTOP);
  // The stall outlasts the lease: the requester sees the replier's liveliness lost.
  ASSERT_TRUE(fsnav_test::eventually([&] { return !requester.replier_present(); }, 20000ms))
      << "the stopped replier's liveliness was never lost";
  peer.signal(SIGCONT);
  auto reply = requester.call(*request, 10000ms);
  ASSERT_TRUE(reply) << fsnav::dds::to_string(reply.error());
  EXPECT_EQ(std::string((*reply)->step_context), std::string("reply to ") + (*reply)->request_id);
}

}  // namespace
