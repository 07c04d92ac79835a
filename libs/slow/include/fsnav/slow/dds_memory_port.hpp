#pragma once
// The real MemoryPort: request/reply with the memory_store over fsnav/memory/query|reply.
#include <chrono>
#include <string>

#include "fsnav/common/dds/request_reply.hpp"
#include "fsnav/slow/ports.hpp"

namespace fsnav::slow {

class DdsMemoryPort : public MemoryPort {
 public:
  DdsMemoryPort(const dds::Participant& participant, const std::string& requester_name,
                std::chrono::milliseconds timeout)
      : requester_(participant, topics::kMemoryQuery, topics::kMemoryReply, requester_name), timeout_(timeout) {}

  std::optional<dds::Sample<fsnav_msg_MemoryReply>> query(fsnav_msg_MemoryQuery& query) override {
    auto reply = requester_.call(query, timeout_);
    if (!reply) return std::nullopt;
    return std::move(*reply);
  }

 private:
  dds::Requester<fsnav_msg_MemoryQuery, fsnav_msg_MemoryReply> requester_;
  std::chrono::milliseconds timeout_;
};

}  // namespace fsnav::slow
