#pragma once
// Typed data writer with the topic's QoS profile and a 1 s AUTOMATIC liveliness lease.
#include <chrono>

#include "fsnav/common/dds/topic.hpp"
#include "fsnav/common/wait.hpp"

namespace fsnav::dds {

template <class T>
class Writer {
 public:
  Writer(const Participant& participant, const TopicSpec<T>& spec) : topic_(participant, spec) {
    Qos qos(spec.qos);
    entity_ = Entity(check(dds_create_writer(participant.handle(), topic_.handle(), qos.get(), nullptr),
                           spec.name));
  }

  // Throws on a DDS error: a writer that cannot write is a broken process, not a data problem.
  void write(const T& sample) { check(dds_write(entity_.handle(), &sample), topic_.spec().name); }
  void write(const Sample<T>& sample) { write(*sample); }

  // Number of readers currently matched.
  uint32_t matched_readers() const {
    dds_publication_matched_status_t status{};
    dds_get_publication_matched_status(entity_.handle(), &status);
    return status.current_count;
  }

  // Waits until at least `count` readers match; false on timeout.
  bool wait_for_readers(uint32_t count, std::chrono::milliseconds timeout) const {
    return wait_until([&] { return matched_readers() >= count; }, timeout);
  }

  dds_entity_t handle() const { return entity_.handle(); }
  const char* topic_name() const { return topic_.spec().name; }

 private:
  Topic<T> topic_;
  Entity entity_;
};

}  // namespace fsnav::dds
