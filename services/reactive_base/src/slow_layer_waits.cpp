#include "fsnav/reactive_base/slow_layer_waits.hpp"

namespace fsnav::reactive_base {

std::chrono::milliseconds gate_wait(const ServiceConfig& config, bool fast_sim) {
  return std::chrono::milliseconds(fast_sim ? config.gate_timeout_fast_ms : config.gate_timeout_ms);
}

std::chrono::milliseconds command_wait(const ServiceConfig& config, bool fast_sim) {
  return std::chrono::milliseconds(fast_sim ? config.command_timeout_fast_ms : config.command_timeout_ms);
}

FallbackCause fallback_cause(dds::RequestError error) {
  switch (error) {
    case dds::RequestError::ReplierLost: return FallbackCause::DeliberatorLost;
    case dds::RequestError::NoReplier: return FallbackCause::NoDeliberator;
    case dds::RequestError::Timeout: break;
  }
  return FallbackCause::Timeout;
}

}  // namespace fsnav::reactive_base
