#include "fsnav/common/dds/peer_monitor.hpp"

#include <cstdio>
#include <set>

#include "fsnav/common/dds/sample.hpp"

namespace fsnav::dds {

std::string guid_to_hex(const dds_guid_t& guid) {
  std::string out;
  char byte[3];
  for (unsigned char v : guid.v) {
    std::snprintf(byte, sizeof(byte), "%02x", v);
    out += byte;
  }
  return out;
}

namespace {
std::string service_of(const dds_builtintopic_participant_t& sample) {
  void* data = nullptr;
  size_t size = 0;
  if (!sample.qos || !dds_qget_userdata(sample.qos, &data, &size) || data == nullptr) return {};
  std::string user_data(static_cast<const char*>(data), size);
  dds_free(data);
  const std::string prefix = kServiceUserDataPrefix;
  if (user_data.rfind(prefix, 0) != 0) return {};
  return user_data.substr(prefix.size());
}
}  // namespace

PeerMonitor::PeerMonitor(const Participant& participant, Callback on_join, Callback on_leave)
    : reader_(check(dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr),
                    "DCPSParticipant reader")),
      on_join_(std::move(on_join)),
      on_leave_(std::move(on_leave)) {
  dds_guid_t own{};
  check(dds_get_guid(participant.handle(), &own), "dds_get_guid");
  own_key_ = guid_to_hex(own);
}

void PeerMonitor::poll() {
  constexpr size_t kBatch = 16;
  void* samples[kBatch] = {};
  dds_sample_info_t infos[kBatch];
  for (;;) {
    const dds_return_t n = dds_take(reader_.handle(), samples, infos, kBatch, kBatch);
    if (n <= 0) return;
    for (dds_return_t i = 0; i < n; ++i) {
      const auto* sample = static_cast<const dds_builtintopic_participant_t*>(samples[i]);
      const std::string key = guid_to_hex(sample->key);
      if (key == own_key_) continue;
      const bool alive = infos[i].instance_state == DDS_IST_ALIVE;
      if (alive && infos[i].valid_data) {
        const std::string service = service_of(*sample);
        if (service.empty() || peers_.count(key)) continue;
        const Peer& peer = peers_[key] = Peer{service, key};
        if (on_join_) on_join_(peer);
      } else if (!alive) {
        auto it = peers_.find(key);
        if (it == peers_.end()) continue;
        const Peer peer = it->second;
        peers_.erase(it);
        if (on_leave_) on_leave_(peer);
      }
    }
    dds_return_loan(reader_.handle(), samples, n);
  }
}

std::vector<std::string> PeerMonitor::services() const {
  std::set<std::string> names;
  for (const auto& [key, peer] : peers_) names.insert(peer.service);
  return {names.begin(), names.end()};
}

}  // namespace fsnav::dds
