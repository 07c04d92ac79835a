#pragma once
// What the two replayers (JSON lines and MCAP) share: waiting for their readers before the
// first sample, and sleeping until a sample's recorded time without missing Ctrl-C.
#include <chrono>
#include <vector>

#include "fsnav/spy/topic_codec.hpp"

namespace fsnav::spy {

using ReplayClock = std::chrono::steady_clock;

// Sleeps until `deadline` in short steps; false when shutdown was requested.
bool sleep_until(ReplayClock::time_point deadline);

// Waits until every writer has a reader (or the timeout), then a little longer: a writer
// that sees its reader does not mean the reader has seen the writer yet, and a volatile
// sample sent before that is lost.
void wait_for_readers(const std::vector<const ReplayWriter*>& writers, std::chrono::milliseconds timeout);

}  // namespace fsnav::spy
