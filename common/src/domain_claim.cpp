#include "fsnav/common/domain_claim.hpp"

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <fstream>
#include <thread>

#include <spdlog/spdlog.h>

#include "fsnav/common/dds/participant.hpp"
#include "fsnav/common/dds/peer_monitor.hpp"

namespace fsnav {

namespace fs = std::filesystem;

namespace {

fs::path lock_path(const fs::path& lock_dir, int domain) {
  return lock_dir / ("domain-" + std::to_string(domain) + ".lock");
}

std::string holder_of(const fs::path& path) {
  std::ifstream in(path);
  std::string pid;
  std::getline(in, pid);
  return pid.empty() ? "an unknown process" : "pid " + pid;
}

// Locks the domain's lock file and writes this process's pid into it, for the message another
// claimant gets; or why it cannot.
Expected<FileLock, std::string> lock_domain(const fs::path& lock_dir, int domain) {
  const fs::path path = lock_path(lock_dir, domain);
  auto lock = FileLock::try_acquire(path);
  if (!lock) {
    if (!lock.error().held) return unexpected(lock.error().message);
    return unexpected("DDS domain " + std::to_string(domain) + " is held by another fsnav stack (" + holder_of(path) +
                      ", lock file " + path.string() + ")");
  }
  if (!lock->write_contents(std::to_string(::getpid()) + "\n")) spdlog::debug("could not write the pid into {}", path.string());
  return std::move(*lock);
}

// Cyclone's unicast discovery port for participant index 0: PB + DG·domain + d1 + PG·0. Bound
// means some DDS participant (of any vendor or program) already lives on the domain here.
bool discovery_port_free(int domain) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return false;
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(static_cast<uint16_t>(7400 + 250 * domain + 10));
  address.sin_addr.s_addr = htonl(INADDR_ANY);
  const bool bound = ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
  ::close(fd);
  return bound;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

}  // namespace

std::vector<std::string> fsnav_participants_on(int domain, std::chrono::milliseconds window) {
  dds::Participant participant(domain, "domain-check");
  std::vector<std::string> found;
  dds::PeerMonitor monitor(participant, [&](const dds::Peer& peer) {
    found.push_back(peer.service + " (guid " + peer.key + ")");
  });
  const auto until = std::chrono::steady_clock::now() + window;
  while (std::chrono::steady_clock::now() < until) {
    monitor.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  monitor.poll();
  return found;
}

Expected<DomainClaim, std::string> DomainClaim::claim(const fs::path& lock_dir, int domain,
                                                      std::chrono::milliseconds presence_window) {
  auto lock = lock_domain(lock_dir, domain);
  if (!lock) return unexpected(lock.error());
  DomainClaim held(std::move(*lock), domain);  // released again if the domain is in use
  const auto present = fsnav_participants_on(domain, presence_window);
  if (!present.empty())
    return unexpected("DDS domain " + std::to_string(domain) + " already has fsnav participants: " + joined(present));
  return held;
}

Expected<DomainClaim, std::string> claim_free_domain(const fs::path& lock_dir, int first, int last, int offset,
                                                     std::chrono::milliseconds presence_window) {
  const int span = last - first + 1;
  if (span < 1) return unexpected("no DDS domain in [" + std::to_string(first) + ", " + std::to_string(last) + "]");
  for (int k = 0; k < span; ++k) {
    const int domain = first + (offset % span + k) % span;
    if (!discovery_port_free(domain)) {
      spdlog::info("passing over DDS domain {}: its discovery port is in use (another DDS participant)", domain);
      continue;
    }
    auto claim = DomainClaim::claim(lock_dir, domain, presence_window);
    if (claim) return claim;
    spdlog::info("passing over {}", claim.error());
  }
  return unexpected("no free DDS domain in [" + std::to_string(first) + ", " + std::to_string(last) +
                    "]: each is held by another stack or has fsnav participants");
}

}  // namespace fsnav
