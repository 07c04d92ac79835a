#pragma once
// The slow layer's fallback causes (idl/fsnav.idl FallbackCause) by name, and the per-cause
// counts of EpisodeCounters.fallback_causes as an array indexed by the cause, for code that
// loops over the causes instead of naming eleven fields.
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "fsnav/common/topics.hpp"

namespace fsnav::msg {

inline constexpr size_t kFallbackCauseCount = static_cast<size_t>(fsnav_msg_FALLBACK_NO_DELIBERATOR) + 1;

// In enum order; the names are those of episodes.jsonl and the logs.
inline constexpr std::array<const char*, kFallbackCauseCount> kFallbackCauseNames{
    "none",   "declined", "empty_memory", "outage",  "unparsable",     "budget",
    "watchdog", "breaker", "no_skill",    "deliberator_lost", "timeout", "no_deliberator"};

// Counts indexed by FallbackCause; index 0 (none) is never counted.
using FallbackTally = std::array<uint64_t, kFallbackCauseCount>;

inline const char* fallback_cause_name(fsnav_msg_FallbackCause cause) {
  const auto index = static_cast<size_t>(cause);
  return index < kFallbackCauseCount ? kFallbackCauseNames[index] : "unknown";
}

inline std::optional<fsnav_msg_FallbackCause> fallback_cause_from_name(std::string_view name) {
  for (size_t i = 0; i < kFallbackCauseCount; ++i)
    if (name == kFallbackCauseNames[i]) return static_cast<fsnav_msg_FallbackCause>(i);
  return std::nullopt;
}

inline FallbackTally to_tally(const fsnav_msg_FallbackCounts& c) {
  return FallbackTally{0,          c.declined, c.empty_memory, c.outage,           c.unparsable, c.budget,
                       c.watchdog, c.breaker,  c.no_skill,     c.deliberator_lost, c.timeout,    c.no_deliberator};
}

inline fsnav_msg_FallbackCounts to_counts(const FallbackTally& t) {
  const auto at = [&](fsnav_msg_FallbackCause cause) { return static_cast<uint32_t>(t[static_cast<size_t>(cause)]); };
  return fsnav_msg_FallbackCounts{at(fsnav_msg_FALLBACK_DECLINED),  at(fsnav_msg_FALLBACK_EMPTY_MEMORY),
                                  at(fsnav_msg_FALLBACK_OUTAGE),    at(fsnav_msg_FALLBACK_UNPARSABLE),
                                  at(fsnav_msg_FALLBACK_BUDGET),    at(fsnav_msg_FALLBACK_WATCHDOG),
                                  at(fsnav_msg_FALLBACK_BREAKER),   at(fsnav_msg_FALLBACK_NO_SKILL),
                                  at(fsnav_msg_FALLBACK_DELIBERATOR_LOST), at(fsnav_msg_FALLBACK_TIMEOUT),
                                  at(fsnav_msg_FALLBACK_NO_DELIBERATOR)};
}

}  // namespace fsnav::msg
