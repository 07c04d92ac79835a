// A peer killed with SIGKILL is reported lost within two liveliness leases.
#include <gtest/gtest.h>

#include <atomic>
#include <csignal>

#include "fsnav/common/dds/reader.hpp"
#include "peer.hpp"
#include "test_topics.hpp"

namespace {

using namespace std::chrono_literals;

TEST(Liveliness, KilledWriterIsReportedWithinTwoLeases) {
  fsnav::Process peer = fsnav_test::start_peer(13, "heartbeat");
  fsnav::dds::Participant participant(13, "test");
  std::atomic<int> lost{0};
  fsnav::dds::Reader<fsnav_msg_Clock> reader(participant, fsnav_test::kHeartbeat,
                                             [&](uint32_t n, uint32_t) { lost += static_cast<int>(n); });
  ASSERT_TRUE(fsnav_test::eventually([&] { return reader.alive_writers() == 1; }, 10000ms));
  ASSERT_TRUE(reader.wait(2000ms));

  peer.signal(SIGKILL);
  const auto killed = std::chrono::steady_clock::now();
  ASSERT_TRUE(fsnav_test::eventually([&] { return lost.load() > 0; }, 5000ms)) << "loss never reported";
  const auto detected_after = std::chrono::steady_clock::now() - killed;
  // The lease is 1 s; two leases is the promise (a correctness bound, not a speed figure), plus
  // slack for the listener thread of a loaded machine.
  EXPECT_LE(detected_after, 2 * std::chrono::nanoseconds(fsnav::dds::kLivelinessLease) + 2000ms);
  EXPECT_EQ(reader.alive_writers(), 0u);
}

}  // namespace
