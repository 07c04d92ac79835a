#include "fsnav/spy/spy.hpp"

#include <dds/dds.h>

#include <algorithm>
#include <iomanip>
#include <ostream>
#include <thread>

#include "fsnav/common/dds/peer_monitor.hpp"

namespace fsnav::spy {

namespace {

std::string property(const dds_qos_t* qos, const char* name) {
  char* value = nullptr;
  if (!qos || !dds_qget_prop(qos, name, &value) || !value) return "";
  std::string out = value;
  dds_free(value);
  return out;
}

std::string fsnav_service(const dds_qos_t* qos) {
  void* data = nullptr;
  size_t size = 0;
  if (!qos || !dds_qget_userdata(qos, &data, &size) || !data) return "";
  std::string text(static_cast<const char*>(data), size);
  dds_free(data);
  const std::string prefix = dds::kServiceUserDataPrefix;
  return text.rfind(prefix, 0) == 0 ? text.substr(prefix.size()) : "";
}

std::string entity_name(const dds_qos_t* qos) {
  char* name = nullptr;
  if (!qos || !dds_qget_entity_name(qos, &name) || !name) return "";
  std::string out = name;
  dds_free(name);
  return out;
}

EndpointQos qos_of(const dds_qos_t* qos) {
  EndpointQos out;
  dds_reliability_kind_t reliability;
  dds_duration_t blocking;
  if (dds_qget_reliability(qos, &reliability, &blocking))
    out.reliability = reliability == DDS_RELIABILITY_RELIABLE ? "reliable" : "best_effort";
  dds_durability_kind_t durability;
  if (dds_qget_durability(qos, &durability)) {
    const char* names[] = {"volatile", "transient_local", "transient", "persistent"};
    out.durability = names[durability];
  }
  dds_history_kind_t history;
  int32_t depth = 0;
  if (dds_qget_history(qos, &history, &depth))
    out.history = history == DDS_HISTORY_KEEP_ALL ? "keep_all" : "keep_last " + std::to_string(depth);
  return out;
}

// Takes every sample of a built-in topic reader, calling `each` with the sample and its info.
template <class Sample, class F>
void drain(dds_entity_t reader, F each) {
  constexpr size_t kBatch = 32;
  void* samples[kBatch] = {};
  dds_sample_info_t infos[kBatch];
  for (;;) {
    const dds_return_t n = dds_take(reader, samples, infos, kBatch, kBatch);
    if (n <= 0) return;
    for (dds_return_t i = 0; i < n; ++i)
      if (infos[i].valid_data && infos[i].instance_state == DDS_IST_ALIVE)
        each(*static_cast<const Sample*>(samples[i]));
    dds_return_loan(reader, samples, n);
  }
}

}  // namespace

Snapshot discover(const dds::Participant& participant, std::chrono::milliseconds wait) {
  dds::Entity participants(dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, nullptr, nullptr));
  dds::Entity publications(dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSPUBLICATION, nullptr, nullptr));
  dds::Entity subscriptions(dds_create_reader(participant.handle(), DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, nullptr, nullptr));
  std::this_thread::sleep_for(wait);

  dds_guid_t own{};
  dds_get_guid(participant.handle(), &own);
  const std::string own_key = dds::guid_to_hex(own);
  Snapshot snapshot;
  drain<dds_builtintopic_participant_t>(participants.handle(), [&](const dds_builtintopic_participant_t& p) {
    const std::string key = dds::guid_to_hex(p.key);
    if (key == own_key) return;
    snapshot.participants.push_back({key, fsnav_service(p.qos), property(p.qos, "__ProcessName"),
                                     property(p.qos, "__Pid"), property(p.qos, "__Hostname"), entity_name(p.qos)});
  });
  std::map<std::string, TopicInfo> topics;
  auto add = [&](const dds_builtintopic_endpoint_t& e, bool writer) {
    if (dds::guid_to_hex(e.participant_key) == own_key) return;
    TopicInfo& topic = topics[e.topic_name];
    topic.name = e.topic_name;
    topic.type = e.type_name;
    if (writer && topic.writers++ == 0) topic.writer_qos = qos_of(e.qos);
    if (!writer) ++topic.readers;
  };
  drain<dds_builtintopic_endpoint_t>(publications.handle(), [&](const auto& e) { add(e, true); });
  drain<dds_builtintopic_endpoint_t>(subscriptions.handle(), [&](const auto& e) { add(e, false); });
  for (auto& [name, topic] : topics) snapshot.topics.push_back(topic);
  std::sort(snapshot.participants.begin(), snapshot.participants.end(),
            [](const auto& a, const auto& b) { return a.service + a.pid < b.service + b.pid; });
  return snapshot;
}

// OMG's DDSI-RTPS vendor ids (dds-foundation.org, "DDS-RTPS Vendor and Product IDs").
std::string vendor_of(const std::string& guid_hex) {
  if (guid_hex.size() != 32 || guid_hex.find_first_not_of("0123456789abcdef") != std::string::npos) return "";
  static const std::map<std::string, std::string> vendors{
      {"0101", "RTI Connext DDS"},
      {"0102", "ADLINK OpenSplice DDS"},
      {"0103", "OCI OpenDDS"},
      {"0104", "MilSoft Mil-DDS"},
      {"0105", "Kongsberg InterCOM DDS"},
      {"0106", "Twin Oaks CoreDX DDS"},
      {"0107", "Lakota Technical Solutions"},
      {"0108", "ICOUP Consulting"},
      {"0109", "ETRI Diamond DDS"},
      {"010a", "RTI Connext DDS Micro"},
      {"010b", "ADLINK Vortex Cafe"},
      {"010c", "PrismTech"},
      {"010d", "ADLINK Vortex Lite"},
      {"010e", "Technicolor Qeo"},
      {"010f", "eProsima Fast DDS"},
      {"0110", "Eclipse Cyclone DDS"},
      {"0111", "GurumNetworks GurumDDS"},
      {"0112", "Atostek RustDDS"},
  };
  const std::string id = guid_hex.substr(0, 4);
  const auto found = vendors.find(id);
  return found != vendors.end() ? found->second : "vendor 0x" + id;
}

std::string guid_prefix_of(const std::string& guid_hex) { return guid_hex.substr(0, 24); }

std::string describe(const ParticipantInfo& p) {
  if (!p.service.empty()) return p.service;
  const std::string vendor = vendor_of(p.key);
  std::string text = (vendor.empty() ? "unknown vendor" : vendor) + " participant ";
  text += p.name.empty() ? "without a name" : "\"" + p.name + "\"";
  return text + ", guid prefix " + guid_prefix_of(p.key);
}

void print_snapshot(const Snapshot& snapshot, std::ostream& out) {
  out << "participants (" << snapshot.participants.size() << ")\n";
  for (const auto& p : snapshot.participants) {
    if (p.service.empty()) {  // another DDS application: pid and host only when Cyclone made it
      out << "  " << describe(p);
      if (!p.pid.empty()) out << ", " << p.process << " pid " << p.pid << " host " << p.host;
      out << "\n";
      continue;
    }
    out << "  " << std::left << std::setw(20) << p.service << std::setw(22) << p.process << " pid " << std::setw(8)
        << p.pid << " host " << p.host << "\n";
  }
  out << "topics (" << snapshot.topics.size() << ")\n";
  for (const auto& t : snapshot.topics) {
    out << "  " << std::left << std::setw(28) << t.name << std::setw(30) << t.type << " writers " << t.writers
        << " readers " << t.readers;
    if (t.writers > 0)
      out << "  [" << t.writer_qos.reliability << ", " << t.writer_qos.durability << ", " << t.writer_qos.history
          << "]";
    out << "\n";
  }
}

nlohmann::json snapshot_json(const Snapshot& snapshot) {
  nlohmann::json out{{"participants", nlohmann::json::array()}, {"topics", nlohmann::json::array()}};
  for (const auto& p : snapshot.participants)
    out["participants"].push_back({{"service", p.service},
                                   {"process", p.process},
                                   {"pid", p.pid},
                                   {"host", p.host},
                                   {"guid", p.key},
                                   {"guid_prefix", guid_prefix_of(p.key)},
                                   {"vendor", vendor_of(p.key)},
                                   {"name", p.name},
                                   {"description", describe(p)}});
  for (const auto& t : snapshot.topics)
    out["topics"].push_back({{"name", t.name},
                             {"type", t.type},
                             {"writers", t.writers},
                             {"readers", t.readers},
                             {"reliability", t.writer_qos.reliability},
                             {"durability", t.writer_qos.durability},
                             {"history", t.writer_qos.history}});
  return out;
}

std::vector<std::string> known_topics() {
  std::vector<std::string> names;
  for (const auto& codec : topic_codecs()) names.push_back(codec->name());
  return names;
}

std::unique_ptr<Tap> open_tap(const dds::Participant& participant, const std::string& topic) {
  const auto codecs = topic_codecs();
  const TopicCodec* codec = find_codec(codecs, topic);
  return codec ? codec->open_tap(participant, Payloads::Summarised) : nullptr;
}

}  // namespace fsnav::spy
