#include "fsnav/spy/replay_pacing.hpp"

#include <algorithm>
#include <thread>

#include "fsnav/common/shutdown.hpp"
#include "fsnav/common/wait.hpp"

namespace fsnav::spy {

using namespace std::chrono_literals;

bool sleep_until(ReplayClock::time_point deadline) {
  while (ReplayClock::now() < deadline) {
    if (ShutdownSignal::requested()) return false;
    std::this_thread::sleep_for(std::min<ReplayClock::duration>(deadline - ReplayClock::now(), 50ms));
  }
  return !ShutdownSignal::requested();
}

void wait_for_readers(const std::vector<const ReplayWriter*>& writers, std::chrono::milliseconds timeout) {
  const bool all = wait_until(
      [&] {
        return ShutdownSignal::requested() ||
               std::all_of(writers.begin(), writers.end(), [](const ReplayWriter* w) { return w->matched_readers() > 0; });
      },
      timeout);
  if (all) sleep_until(ReplayClock::now() + 200ms);
}

}  // namespace fsnav::spy
