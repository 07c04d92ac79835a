#pragma once
// Every fsnav topic: name, type and QoS profile (DESIGN.md §3). Processes create their
// readers and writers from these, never from ad-hoc strings.
#include "fsnav.h"  // idlc-generated types
#include "fsnav/common/dds/topic.hpp"

FSNAV_DDS_TYPE(fsnav_msg_EpisodeSpec);
FSNAV_DDS_TYPE(fsnav_msg_Observation);
FSNAV_DDS_TYPE(fsnav_msg_FrameRequest);
FSNAV_DDS_TYPE(fsnav_msg_FrameReply);
FSNAV_DDS_TYPE(fsnav_msg_PerceptionFrame);
FSNAV_DDS_TYPE(fsnav_msg_Action);
FSNAV_DDS_TYPE(fsnav_msg_Clock);
FSNAV_DDS_TYPE(fsnav_msg_Keyframe);
FSNAV_DDS_TYPE(fsnav_msg_SemanticObservation);
FSNAV_DDS_TYPE(fsnav_msg_MemoryQuery);
FSNAV_DDS_TYPE(fsnav_msg_MemoryReply);
FSNAV_DDS_TYPE(fsnav_msg_GateRequest);
FSNAV_DDS_TYPE(fsnav_msg_GateReply);
FSNAV_DDS_TYPE(fsnav_msg_Trigger);
FSNAV_DDS_TYPE(fsnav_msg_Command);
FSNAV_DDS_TYPE(fsnav_msg_EpisodeResult);
FSNAV_DDS_TYPE(fsnav_msg_StepTrace);
FSNAV_DDS_TYPE(fsnav_msg_OracleQuery);
FSNAV_DDS_TYPE(fsnav_msg_OracleReply);

namespace fsnav::topics {

using dds::QosProfile;
using dds::TopicSpec;

inline const TopicSpec<fsnav_msg_EpisodeSpec> kEpisodeSpec{"fsnav/episode/spec", {QosProfile::State, 4}};
inline const TopicSpec<fsnav_msg_EpisodeResult> kEpisodeResult{"fsnav/episode/result", {QosProfile::State, 64}};
inline const TopicSpec<fsnav_msg_Observation> kObservation{"fsnav/sensors/observation", {QosProfile::Sensor, 2}};
inline const TopicSpec<fsnav_msg_FrameRequest> kFrameRequest{"fsnav/sensors/frame_request", {QosProfile::Request, 16}};
inline const TopicSpec<fsnav_msg_FrameReply> kFrameReply{"fsnav/sensors/frame_reply", {QosProfile::Request, 16}};
inline const TopicSpec<fsnav_msg_PerceptionFrame> kPerception{"fsnav/perception/frame", {QosProfile::Sensor, 2}};
inline const TopicSpec<fsnav_msg_Action> kAction{"fsnav/control/action", {QosProfile::Sensor, 2}};
inline const TopicSpec<fsnav_msg_Clock> kClock{"fsnav/sim/clock", {QosProfile::Sensor, 1}};
inline const TopicSpec<fsnav_msg_Keyframe> kKeyframe{"fsnav/memory/keyframe", {QosProfile::Request, 16}};
inline const TopicSpec<fsnav_msg_SemanticObservation> kMemoryObservation{"fsnav/memory/observation",
                                                                         {QosProfile::Request, 16}};
inline const TopicSpec<fsnav_msg_MemoryQuery> kMemoryQuery{"fsnav/memory/query", {QosProfile::Request, 16}};
inline const TopicSpec<fsnav_msg_MemoryReply> kMemoryReply{"fsnav/memory/reply", {QosProfile::Request, 16}};
inline const TopicSpec<fsnav_msg_GateRequest> kGateRequest{"fsnav/gate/request", {QosProfile::Request, 16}};
inline const TopicSpec<fsnav_msg_GateReply> kGateReply{"fsnav/gate/reply", {QosProfile::Request, 16}};
inline const TopicSpec<fsnav_msg_Trigger> kTrigger{"fsnav/delib/trigger", {QosProfile::Request, 16}};
inline const TopicSpec<fsnav_msg_Command> kCommand{"fsnav/delib/command", {QosProfile::State, 16}};
inline const TopicSpec<fsnav_msg_StepTrace> kStepTrace{"fsnav/trace/step", {QosProfile::Sensor, 8}};
inline const TopicSpec<fsnav_msg_OracleQuery> kOracleQuery{"fsnav/sim/oracle_query", {QosProfile::Request, 16}};
inline const TopicSpec<fsnav_msg_OracleReply> kOracleReply{"fsnav/sim/oracle_reply", {QosProfile::Request, 16}};

}  // namespace fsnav::topics

// Every topic constant above, for tools that handle all topics generically (fsnav-spy).
#define FSNAV_FOR_EACH_TOPIC(X)                                                                                  \
  X(kEpisodeSpec) X(kEpisodeResult) X(kObservation) X(kFrameRequest) X(kFrameReply) X(kPerception) X(kAction)      \
  X(kClock) X(kKeyframe) X(kMemoryObservation) X(kMemoryQuery) X(kMemoryReply) X(kGateRequest) X(kGateReply)       \
  X(kTrigger) X(kCommand) X(kStepTrace) X(kOracleQuery) X(kOracleReply)
