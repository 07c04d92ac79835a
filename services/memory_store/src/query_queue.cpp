#include "fsnav/memory_store/query_queue.hpp"

namespace fsnav::memory_store {

void QueryQueue::push(dds::Sample<fsnav_msg_MemoryQuery> query, Clock::time_point now) {
  waiting_.push_back(Waiting{std::move(query), now + wait_});
}

void QueryQueue::answer_ready(Clock::time_point now, const Send& send) {
  for (auto it = waiting_.begin(); it != waiting_.end();) {
    const bool on_time = service_.writes_arrived_for(*it->query);
    if (!on_time && now < it->deadline) {
      ++it;
      continue;
    }
    dds::Sample<fsnav_msg_MemoryReply> reply;
    service_.answer(*it->query, *reply);
    send(*it->query, *reply, on_time);
    it = waiting_.erase(it);
  }
}

}  // namespace fsnav::memory_store
