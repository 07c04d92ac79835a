#pragma once
// fsnav-spy: what is on a running domain, without restarting anything.
//   list     participants (service, process, pid, host), topics with types, writer and reader counts, QoS
//   echo     samples of one fsnav topic as JSON lines (images summarised)
//   hz       sample rate of one fsnav topic
#include <chrono>
#include <functional>
#include <iosfwd>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fsnav/common/dds/participant.hpp"
#include "fsnav/spy/topic_codec.hpp"

namespace fsnav::spy {

struct ParticipantInfo {
  std::string key;      // the participant's GUID, 32 hex digits
  std::string service;  // from fsnav user data; empty for other DDS applications
  std::string process;  // process, pid, host: Cyclone's own properties; empty for other vendors
  std::string pid;
  std::string host;
  std::string name;     // the participant's entity name (ENTITY_NAME QoS); empty when it sent none
};

// The DDS implementation that made a participant, from the first two bytes of its GUID
// prefix: RTPS 2.x asks implementations to put their vendor id there (OMG's vendor id
// list: 0x010f eProsima Fast DDS, 0x0110 Eclipse Cyclone DDS, ...); "vendor 0x...." for an
// id the list does not hold, "" for a key that is not a GUID.
std::string vendor_of(const std::string& guid_hex);
// The 12-byte GUID prefix (24 hex digits) that names the participant on the wire.
std::string guid_prefix_of(const std::string& guid_hex);
// How `list` names a participant: its fsnav service, or for any other DDS application its
// vendor, participant name and GUID prefix ("eProsima Fast DDS participant \"robot\", guid
// prefix 010f...").
std::string describe(const ParticipantInfo& participant);

struct EndpointQos {
  std::string reliability;
  std::string durability;
  std::string history;
};

struct TopicInfo {
  std::string name;
  std::string type;
  int writers = 0;
  int readers = 0;
  EndpointQos writer_qos;  // of the first writer seen
};

struct Snapshot {
  std::vector<ParticipantInfo> participants;
  std::vector<TopicInfo> topics;
};

// Collects discovery data for `wait` (discovery on loopback settles within a second).
Snapshot discover(const dds::Participant& participant, std::chrono::milliseconds wait);
void print_snapshot(const Snapshot& snapshot, std::ostream& out);
nlohmann::json snapshot_json(const Snapshot& snapshot);

// A reader of one known fsnav topic that yields its samples as JSON (images summarised).
using Tap = TopicTap;

// The fsnav topic names the spy can open (all of common/topics.hpp).
std::vector<std::string> known_topics();
// nullptr when `topic` is not an fsnav topic.
std::unique_ptr<Tap> open_tap(const dds::Participant& participant, const std::string& topic);

}  // namespace fsnav::spy
