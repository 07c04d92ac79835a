#include "fsnav/spy/mcap_recording.hpp"

#include <algorithm>
#include <set>

#include "fsnav/common/shutdown.hpp"
#include "fsnav/spy/fsnav_idl.hpp"
#include "fsnav/spy/mcap_reader.hpp"
#include "fsnav/spy/replay_pacing.hpp"
#include "fsnav/spy/tap_set.hpp"

namespace fsnav::spy {

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

}  // namespace

McapRecordingWriter::McapRecordingWriter(std::ostream& out, mcap::WriterOptions options)
    : writer_(out, std::move(options)) {}

void McapRecordingWriter::add_topic(const std::string& topic, const std::string& type, int domain) {
  if (!idl_defines_struct(type))
    throw mcap::McapError("topic '" + topic + "': type '" + type +
                          "' is not a struct of idl/fsnav.idl, so no schema can describe its messages");
  if (topics_.count(topic)) throw mcap::McapError("topic '" + topic + "' is added twice");
  auto schema = schemas_.find(type);
  if (schema == schemas_.end())
    schema = schemas_.emplace(type, writer_.add_schema(type, kSchemaEncoding, fsnav_idl())).first;
  topics_[topic].channel =
      writer_.add_channel(schema->second, topic, kMessageEncoding, {{"dds_domain", std::to_string(domain)}});
}

void McapRecordingWriter::write(const std::string& topic, const SerializedSample& sample) {
  const auto it = topics_.find(topic);
  if (it == topics_.end()) throw mcap::McapError("message on topic '" + topic + "', which was not added");
  writer_.write(it->second.channel, it->second.sequence++, sample.receive_time_ns, sample.source_time_ns, sample.cdr);
}

TopicCounts record_mcap(const dds::Participant& participant, const RecordOptions& options, std::ostream& out,
                        std::chrono::milliseconds chunk_period) {
  const auto codecs = topic_codecs();
  const auto selected = select_codecs(codecs, options.topics);
  McapRecordingWriter writer(out, {options.compression});
  TopicCounts counts;
  for (const TopicCodec* codec : selected) {
    writer.add_topic(codec->name(), codec->type(), static_cast<int>(participant.domain()));
    counts[codec->name()] = 0;
  }
  TapSet<SerializedTap> taps(participant, selected,
                             [&](const TopicCodec& codec) { return codec.open_serialized_tap(participant); });
  const auto write = [&](const TopicCodec& codec, const SerializedSample& sample) {
    writer.write(codec.name(), sample);
    ++counts[codec.name()];
  };
  const auto start = Clock::now();
  auto chunk_opened = start;
  const auto done = [&] {
    return ShutdownSignal::requested() ||
           (options.duration_s > 0 && Clock::now() - start >= std::chrono::duration<double>(options.duration_s));
  };
  while (!done()) {
    taps.drain(100ms, write);
    if (Clock::now() - chunk_opened >= chunk_period) {
      writer.finish_chunk();
      chunk_opened = Clock::now();
    }
  }
  taps.take_all(write);
  writer.close();
  return counts;
}

namespace {

// The codec a channel's messages replay through; nullptr (and the reason on `problems`) when
// they cannot.
const TopicCodec* replayable(const mcap::Reader& reader, const mcap::Channel& channel,
                             const std::vector<std::unique_ptr<TopicCodec>>& codecs, std::ostream& problems) {
  const std::string what = "channel " + std::to_string(channel.id) + " '" + channel.topic + "'";
  const TopicCodec* codec = find_codec(codecs, channel.topic);
  if (!codec) {
    problems << what << " is not an fsnav topic; its messages are skipped\n";
    return nullptr;
  }
  if (channel.message_encoding != kMessageEncoding) {
    problems << what << ": message encoding '" << channel.message_encoding << "', not cdr; its messages are skipped\n";
    return nullptr;
  }
  const auto schema = reader.schemas().find(channel.schema_id);
  if (schema == reader.schemas().end() || schema->second.name != codec->type()) {
    problems << what << ": schema '" << (schema == reader.schemas().end() ? "(none)" : schema->second.name)
             << "' is not the topic's type " << codec->type() << "; its messages are skipped\n";
    return nullptr;
  }
  return codec;
}

}  // namespace

ReplaySummary replay_mcap(const dds::Participant& participant, std::istream& in, const ReplayOptions& options,
                          std::ostream& problems) {
  const auto codecs = topic_codecs();
  const std::set<std::string> wanted(options.topics.begin(), options.topics.end());
  mcap::Reader reader(in, problems);

  std::map<uint16_t, const TopicCodec*> routes;  // channel -> codec, once judged
  std::map<const TopicCodec*, std::unique_ptr<SerializedPublisher>> publishers;
  std::vector<const ReplayWriter*> writers;
  const auto route = [&](const mcap::Channel& channel) -> SerializedPublisher* {
    auto [it, fresh] = routes.emplace(channel.id, nullptr);
    if (fresh && (wanted.empty() || wanted.count(channel.topic))) it->second = replayable(reader, channel, codecs, problems);
    if (!it->second) return nullptr;
    auto& publisher = publishers[it->second];
    if (!publisher) {
      publisher = it->second->open_serialized_publisher(participant);
      writers.push_back(publisher.get());
    }
    return publisher.get();
  };

  ReplaySummary summary;
  auto message = reader.next();
  // The writers of the channels the file defines before its first message (the recorder
  // defines them all up front) wait for their readers together.
  for (const auto& [id, channel] : reader.channels()) route(channel);
  wait_for_readers(writers, options.discovery);

  const auto start = ReplayClock::now();
  const uint64_t first_time = message ? message->log_time : 0;
  for (; message; message = reader.next()) {
    const mcap::Channel* channel = reader.channel_of(*message);
    SerializedPublisher* publisher = channel ? route(*channel) : nullptr;
    if (!publisher) continue;
    const double t = static_cast<double>(message->log_time - std::min(first_time, message->log_time)) * 1e-9;
    if (options.rate > 0 &&
        !sleep_until(start + std::chrono::duration_cast<ReplayClock::duration>(std::chrono::duration<double>(t / options.rate))))
      break;
    if (publisher->publish(message->data)) {
      ++summary.published[channel->topic];
    } else {
      ++summary.malformed;
      problems << channel->topic << " message " << message->sequence << ": not a valid CDR sample of its type; skipped\n";
    }
  }
  for (auto& [codec, publisher] : publishers) publisher->wait_for_acks(2000ms);
  summary.torn_tail = reader.torn();
  summary.malformed += reader.damaged_chunks();
  return summary;
}

McapRecordingInfo inspect_mcap(std::istream& in, std::ostream& problems) {
  mcap::Reader reader(in, problems);
  McapRecordingInfo info;
  info.library = reader.library();
  uint64_t first = UINT64_MAX, last = 0;
  while (auto message = reader.next()) {
    first = std::min(first, message->log_time);
    last = std::max(last, message->log_time);
    const mcap::Channel* channel = reader.channel_of(*message);
    ++info.messages[channel ? channel->topic : "(channel " + std::to_string(message->channel_id) + ", undefined)"];
  }
  for (const auto& [id, channel] : reader.channels()) {
    info.messages.emplace(channel.topic, 0);
    const auto schema = reader.schemas().find(channel.schema_id);
    info.types[channel.topic] = schema == reader.schemas().end() ? "(no schema)" : schema->second.name;
  }
  if (last >= first && first != UINT64_MAX) info.duration_s = static_cast<double>(last - first) * 1e-9;
  info.damaged_chunks = reader.damaged_chunks();
  info.torn = reader.torn();
  info.finished = reader.finished();
  return info;
}

void print_mcap_info(const std::string& path, const McapRecordingInfo& info, std::ostream& out) {
  out << path << ": MCAP written by " << (info.library.empty() ? "(unnamed)" : info.library) << ", "
      << info.duration_s << " s\n";
  for (const auto& [topic, n] : info.messages) {
    const auto type = info.types.find(topic);
    out << "  " << topic << " " << n << (type == info.types.end() ? "" : "  [" + type->second + "]") << "\n";
  }
  out << "damaged chunks: " << info.damaged_chunks << "\n";
  if (info.torn) out << "the file ends mid-record: its recorder did not close it; read up to its last whole chunk\n";
  else if (!info.finished) out << "the file has no footer: its recorder did not close it (killed?); every chunk was read\n";
}

}  // namespace fsnav::spy
