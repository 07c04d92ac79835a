// QueryQueue: a query of step k is answered once the writes of step k are in, or when its
// wait runs out (then marked late); queries leave in arrival order.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "dds_builders.hpp"
#include "fsnav/memory_store/query_queue.hpp"

namespace {

using namespace std::chrono_literals;
using namespace fsnav;
using namespace fsnav::memory_store;
using namespace fsnav::memory_store::fixtures;

struct Sent {
  long step;
  fsnav_msg_ReplyStatus status;
  std::string room;
  bool on_time;
};

class Queue : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(service.on_episode(*episode_sample("ep-1")).has_value()); }

  void push(long step, QueryQueue::Clock::time_point at) {
    auto q = query_sample("ep-1", fsnav_msg_MEMORY_RETRIEVE, 0, 2.5, 4.5);
    q->step = static_cast<int32_t>(step);
    queue.push(std::move(q), at);
  }

  void answer_ready(QueryQueue::Clock::time_point now) {
    queue.answer_ready(now, [&](const fsnav_msg_MemoryQuery& q, fsnav_msg_MemoryReply& r, bool on_time) {
      sent.push_back(Sent{q.step, r.status, r.room_estimate, on_time});
    });
  }

  // The base's writes of one step: its keyframe, then the observation naming it.
  void write_step(uint32_t step) {
    ASSERT_FALSE(service.on_keyframe(*keyframe_sample("ep-1", step, 0, 0.5, 4.5, 0.0)));
    ASSERT_FALSE(service.on_observation(*observation_sample("ep-1", step, 0, 2.0, 4.0, 3.0, 5.0, "kitchen")));
  }

  const QueryQueue::Clock::time_point t0{};
  MemoryService service{small_config()};
  QueryQueue queue{service, 500ms};
  std::vector<Sent> sent;
};

TEST_F(Queue, AQueryThatOvertookTheWritesOfItsStepIsAnsweredWhenTheyLand) {
  push(1, t0);
  answer_ready(t0 + 10ms);
  EXPECT_TRUE(sent.empty()) << "answered before the writes of step 1";
  write_step(1);
  answer_ready(t0 + 20ms);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_TRUE(sent[0].on_time);
  EXPECT_EQ(sent[0].status, fsnav_msg_STATUS_OK);
  EXPECT_EQ(sent[0].room, "kitchen");
  EXPECT_TRUE(queue.empty());
}

TEST_F(Queue, AQueryWhoseWritesNeverComeIsAnsweredLateWithWhatIsThere) {
  push(1, t0);
  answer_ready(t0 + 499ms);
  EXPECT_TRUE(sent.empty());
  answer_ready(t0 + 500ms);
  ASSERT_EQ(sent.size(), 1u);
  EXPECT_FALSE(sent[0].on_time);
  EXPECT_EQ(sent[0].status, fsnav_msg_STATUS_EMPTY);
}

TEST_F(Queue, EachQueryWaitsForItsOwnStepOnly) {
  write_step(1);
  push(2, t0);
  push(1, t0 + 1ms);
  answer_ready(t0 + 2ms);
  ASSERT_EQ(sent.size(), 1u) << "step 1's query need not wait behind step 2's";
  EXPECT_EQ(sent[0].step, 1);
  write_step(2);
  answer_ready(t0 + 3ms);
  ASSERT_EQ(sent.size(), 2u);
  EXPECT_EQ(sent[1].step, 2);
  EXPECT_TRUE(sent[1].on_time);
}

}  // namespace
