#pragma once
// A waitset loop: handlers run on the calling thread when their reader has data,
// with a timeout so the caller can do periodic work, and a wake-up for shutdown.
#include <chrono>
#include <functional>
#include <vector>

#include "fsnav/common/dds/entity.hpp"
#include "fsnav/common/dds/participant.hpp"

namespace fsnav::dds {

class WaitSet {
 public:
  explicit WaitSet(const Participant& participant);

  // Runs `handler` whenever `reader` has unread data.
  void attach(dds_entity_t reader, std::function<void()> handler);

  // Waits up to `timeout`, runs the handlers of every ready reader; returns how many ran.
  int dispatch(std::chrono::milliseconds timeout);

  // Makes a blocked dispatch() return at once (safe from another thread).
  void wake();

 private:
  struct Attachment {
    Entity condition;
    std::function<void()> handler;
  };
  Entity waitset_;
  Entity guard_;
  std::vector<Attachment> attachments_;
};

}  // namespace fsnav::dds
