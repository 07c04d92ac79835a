#pragma once
// A loopback TCP port for a test or bench stack's vlm_proxy, so that it neither collides
// with a stack on the default port nor lets an admin command reach someone else's proxy.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <stdexcept>

namespace fsnav {

// A port the kernel reports free on 127.0.0.1 now (bound to port 0, then released). Another
// process could take it before the caller binds it; on one machine's loopback that is rare.
inline int free_loopback_port() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  if (fd < 0) throw std::runtime_error("free_loopback_port: no socket");
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof(address);
  const bool ok = ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0 &&
                  ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) == 0;
  ::close(fd);
  if (!ok) throw std::runtime_error("free_loopback_port: cannot bind 127.0.0.1:0");
  return ntohs(address.sin_port);
}

}  // namespace fsnav
