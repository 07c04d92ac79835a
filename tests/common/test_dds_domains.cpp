// Two stacks on different domains do not see each other.
#include <gtest/gtest.h>

#include "fsnav/common/dds/peer_monitor.hpp"
#include "fsnav/common/dds/reader.hpp"
#include "fsnav/common/dds/writer.hpp"
#include "peer.hpp"
#include "test_topics.hpp"

namespace {

using namespace std::chrono_literals;

TEST(Domains, StacksOnDifferentDomainsAreIsolated) {
  fsnav::dds::Participant stack_a(18, "sim_bridge");
  fsnav::dds::Participant stack_b(19, "reactive_base");
  fsnav::dds::Participant listener_a(18, "listener");
  fsnav::dds::Writer<fsnav_msg_Clock> writer(stack_a, fsnav_test::kHeartbeat);
  fsnav::dds::Reader<fsnav_msg_Clock> same_domain(listener_a, fsnav_test::kHeartbeat);
  fsnav::dds::Reader<fsnav_msg_Clock> other_domain(stack_b, fsnav_test::kHeartbeat);

  ASSERT_TRUE(writer.wait_for_readers(1, 5000ms));
  fsnav_msg_Clock beat{1.0, false};
  writer.write(beat);
  EXPECT_TRUE(same_domain.wait(5000ms));
  EXPECT_FALSE(other_domain.wait(500ms));
  EXPECT_EQ(writer.matched_readers(), 1u);

  fsnav::dds::PeerMonitor monitor_b(stack_b);
  fsnav::dds::PeerMonitor monitor_a(listener_a);
  ASSERT_TRUE(fsnav_test::eventually(
      [&] {
        monitor_a.poll();
        return !monitor_a.services().empty();
      },
      5000ms));
  monitor_b.poll();
  EXPECT_EQ(monitor_a.services(), (std::vector<std::string>{"sim_bridge"}));
  EXPECT_TRUE(monitor_b.services().empty());
}

}  // namespace
