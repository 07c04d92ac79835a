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
#include "topic_codec.hpp"

namespace fsnav::spy {

struct ParticipantInfo {
  std::string key;
  std::string service;  // from fsnav user data; empty for other DDS applications
  std::string process;
  std::string pid;
  std::string host;
};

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
