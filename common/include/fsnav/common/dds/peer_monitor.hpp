#pragma once
// Watches the built-in DCPSParticipant topic for fsnav services joining and leaving the
// domain. The service name comes from the participant's user data ("fsnav:<name>").
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "fsnav/common/dds/entity.hpp"
#include "fsnav/common/dds/participant.hpp"

namespace fsnav::dds {

struct Peer {
  std::string service;
  std::string key;  // participant GUID as hex
};

class PeerMonitor {
 public:
  using Callback = std::function<void(const Peer&)>;

  PeerMonitor(const Participant& participant, Callback on_join = {}, Callback on_leave = {});

  // Reads discovery updates and runs the callbacks; call it from the service loop.
  void poll();

  // Distinct service names currently present, not counting this participant.
  std::vector<std::string> services() const;

 private:
  Entity reader_;
  std::string own_key_;
  Callback on_join_;
  Callback on_leave_;
  std::map<std::string, Peer> peers_;  // by participant key
};

std::string guid_to_hex(const dds_guid_t& guid);

}  // namespace fsnav::dds
