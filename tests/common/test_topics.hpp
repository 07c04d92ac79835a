#pragma once
// Topics used only by the DDS tests, and the list of every IDL type they round-trip.
#include <string>

#include "fsnav/common/topics.hpp"

#define FSNAV_FOR_EACH_MESSAGE(X)                                                                    \
  X(EpisodeSpec) X(Observation) X(PerceptionFrame) X(Action) X(Clock) X(Keyframe) X(SemanticObservation) \
  X(MemoryQuery) X(MemoryReply) X(GateRequest) X(GateReply) X(Trigger) X(Command) X(EpisodeResult)       \
  X(StepTrace) X(OracleQuery) X(OracleReply)

namespace fsnav_test {

template <class T>
struct MessageName;
#define FSNAV_MESSAGE_NAME(T) \
  template <>                 \
  struct MessageName<fsnav_msg_##T> { static constexpr const char* value = #T; };
FSNAV_FOR_EACH_MESSAGE(FSNAV_MESSAGE_NAME)
#undef FSNAV_MESSAGE_NAME

// "to peer" and "from peer" topics of the echo round trip for type T.
template <class T>
fsnav::dds::TopicSpec<T> echo_topic(const char* direction) {
  static const std::string to = std::string("fsnav/test/to_peer/") + MessageName<T>::value;
  static const std::string from = std::string("fsnav/test/from_peer/") + MessageName<T>::value;
  return {std::string(direction) == "to" ? to.c_str() : from.c_str(), {fsnav::dds::QosProfile::Request, 8}};
}

inline const fsnav::dds::TopicSpec<fsnav_msg_Clock> kHeartbeat{"fsnav/test/heartbeat", {fsnav::dds::QosProfile::Sensor, 2}};
inline const fsnav::dds::TopicSpec<fsnav_msg_MemoryQuery> kTestRequest{"fsnav/test/request",
                                                                       {fsnav::dds::QosProfile::Request, 8}};
inline const fsnav::dds::TopicSpec<fsnav_msg_MemoryReply> kTestReply{"fsnav/test/reply",
                                                                     {fsnav::dds::QosProfile::Request, 8}};

}  // namespace fsnav_test
