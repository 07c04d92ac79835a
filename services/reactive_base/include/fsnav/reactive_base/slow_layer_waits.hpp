#pragma once
// How long the base's DDS adapter (BaseNode) waits for the slow layer within one step, and
// what a wait for the deliberator that got no command counts as.
#include <chrono>

#include "fsnav/common/dds/request_reply.hpp"
#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/types.hpp"

namespace fsnav::reactive_base {

// `fast_sim`: the sim's Clock says fast mode, else real time (docs/architecture.md "How a step flows").
std::chrono::milliseconds gate_wait(const ServiceConfig& config, bool fast_sim);
std::chrono::milliseconds command_wait(const ServiceConfig& config, bool fast_sim);

// The episode's fallback cause for a trigger the deliberator did not answer.
FallbackCause fallback_cause(dds::RequestError error);

}  // namespace fsnav::reactive_base
