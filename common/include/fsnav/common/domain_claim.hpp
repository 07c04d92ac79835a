#pragma once
// One stack per DDS domain on a machine. A domain is claimed by an exclusive lock on
// `<lock_dir>/domain-<N>.lock`, taken before anything is started on it and held for the
// claimant's life; the kernel drops the lock when the process dies, so a crash never leaves a
// domain taken. Before a claim is granted, the domain is also looked at: fsnav participants
// already present there (a stack that took no lock: another lock folder, an older binary, a
// container) make the claim fail, naming them.
#include <chrono>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "fsnav/common/expected.hpp"
#include "fsnav/common/file_lock.hpp"

namespace fsnav {

class DomainClaim {
 public:
  // Claims `domain`: fails at once, without waiting, when another process holds its lock (the
  // message names the lock file and the holder's pid) or when fsnav participants are seen on
  // the domain within `presence_window` (the message names their services).
  static Expected<DomainClaim, std::string> claim(const std::filesystem::path& lock_dir, int domain,
                                                  std::chrono::milliseconds presence_window);

  int domain() const { return domain_; }

 private:
  DomainClaim(FileLock lock, int domain) : lock_(std::move(lock)), domain_(domain) {}
  FileLock lock_;  // released with the claim
  int domain_ = -1;
};

// The first domain of [first, last], trying first + offset first and wrapping, whose discovery
// port is free (no DDS participant of any program on it) and that can be claimed; every domain
// passed over is logged with its reason. Fails when none can.
Expected<DomainClaim, std::string> claim_free_domain(const std::filesystem::path& lock_dir, int first, int last,
                                                     int offset, std::chrono::milliseconds presence_window);

// The fsnav services (the "fsnav:<service>" participants) present on `domain`, as discovery
// shows them within `window`, with their participant GUIDs: "sim_bridge (guid ...)".
std::vector<std::string> fsnav_participants_on(int domain, std::chrono::milliseconds window);

}  // namespace fsnav
