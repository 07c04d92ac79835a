#pragma once
// Memory queries in arrival order, each answered once the writes of its step are in
// (MemoryService::writes_arrived_for) or once it has waited `wait`: a query of step k
// then sees everything the base wrote up to step k, however DDS ordered the topics.
#include <chrono>
#include <deque>
#include <functional>

#include "fsnav/common/dds/sample.hpp"
#include "fsnav/common/topics.hpp"  // the Sample type descriptors
#include "fsnav/memory_store/memory_service.hpp"

namespace fsnav::memory_store {

class QueryQueue {
 public:
  using Clock = std::chrono::steady_clock;
  // Gets each answered query with its reply; `on_time` is false when its wait ran out first.
  using Send = std::function<void(const fsnav_msg_MemoryQuery& query, fsnav_msg_MemoryReply& reply, bool on_time)>;

  QueryQueue(const MemoryService& service, Clock::duration wait) : service_(service), wait_(wait) {}

  void push(dds::Sample<fsnav_msg_MemoryQuery> query, Clock::time_point now);
  // Answers, in arrival order, every query whose writes are in or whose wait is over at `now`.
  void answer_ready(Clock::time_point now, const Send& send);

  bool empty() const { return waiting_.empty(); }

 private:
  struct Waiting {
    dds::Sample<fsnav_msg_MemoryQuery> query;
    Clock::time_point deadline;
  };
  const MemoryService& service_;
  Clock::duration wait_;
  std::deque<Waiting> waiting_;
};

}  // namespace fsnav::memory_store
