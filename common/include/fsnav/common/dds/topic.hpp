#pragma once
// A topic bound to its generated type, and the static description of an fsnav topic:
// name, type and QoS profile travel together so every process uses the same contract.
#include <string>

#include "fsnav/common/dds/entity.hpp"
#include "fsnav/common/dds/participant.hpp"
#include "fsnav/common/dds/qos.hpp"
#include "fsnav/common/dds/sample.hpp"

namespace fsnav::dds {

template <class T>
struct TopicSpec {
  using value_type = T;
  const char* name;
  QosOptions qos;
};

template <class T>
class Topic {
 public:
  Topic(const Participant& participant, const TopicSpec<T>& spec) : spec_(spec) {
    Qos qos(spec.qos);
    entity_ = Entity(check(
        dds_create_topic(participant.handle(), TypeDescriptor<T>::get(), spec.name, qos.get(), nullptr),
        spec.name));
  }
  dds_entity_t handle() const { return entity_.handle(); }
  const TopicSpec<T>& spec() const { return spec_; }

 private:
  TopicSpec<T> spec_;
  Entity entity_;
};

}  // namespace fsnav::dds
