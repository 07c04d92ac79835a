#include "fsnav/spy/recorder.hpp"

#include <dds/dds.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <memory>
#include <set>
#include <stdexcept>

#include "fsnav/common/shutdown.hpp"
#include "fsnav/spy/replay_pacing.hpp"
#include "fsnav/spy/tap_set.hpp"

namespace fsnav::spy {

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

std::string utc_now() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto millis = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[32];
  const size_t n = std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &utc);
  char millis_text[8];
  std::snprintf(millis_text, sizeof millis_text, ".%03dZ", static_cast<int>(millis));
  return std::string(text, n) + millis_text;
}

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

RecordingFormat format_of(const std::string& path) {
  const auto ends_with = [&](const std::string& suffix) {
    return path.size() > suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  if (ends_with(".mcap")) return RecordingFormat::Mcap;
  if (ends_with(".jsonl")) return RecordingFormat::JsonLines;
  throw std::invalid_argument("'" + path + "': the recording's extension says its format: .mcap or .jsonl");
}

TopicCounts record(const dds::Participant& participant, const RecordOptions& options, std::ostream& out) {
  const auto codecs = topic_codecs();
  const auto selected = select_codecs(codecs, options.topics);
  RecordingHeader header{static_cast<int>(participant.domain()), utc_now(), {}};
  for (const TopicCodec* codec : selected) header.topics.push_back({codec->name(), codec->type()});
  out << header_line(header) << "\n" << std::flush;

  TapSet<TopicTap> taps(participant, selected,
                        [&](const TopicCodec& codec) { return codec.open_tap(participant, Payloads::Full); });
  TopicCounts counts;
  for (const TopicCodec* codec : selected) counts[codec->name()] = 0;
  const auto start = Clock::now();
  const auto done = [&] {
    return ShutdownSignal::requested() || (options.duration_s > 0 && seconds_since(start) >= options.duration_s);
  };
  const auto write = [&](const TopicCodec& codec, const nlohmann::json& sample) {
    out << sample_line(seconds_since(start), codec.name(), sample) << "\n";
    ++counts[codec.name()];
  };
  while (!done()) {
    taps.drain(100ms, write);
    out.flush();  // a killed recorder leaves whole lines, at most the last one torn
  }
  taps.take_all(write);  // what came while the last wait ended
  out.flush();
  return counts;
}

ReplaySummary replay(const dds::Participant& participant, std::istream& in, const ReplayOptions& options,
                     std::ostream& problems) {
  const auto codecs = topic_codecs();
  const std::set<std::string> wanted(options.topics.begin(), options.topics.end());
  RecordingReader reader(in, codecs, wanted, problems);

  std::map<const TopicCodec*, std::unique_ptr<TopicPublisher>> publishers;
  std::vector<const ReplayWriter*> writers;
  auto publisher_of = [&](const TopicCodec* codec) -> TopicPublisher& {
    auto& publisher = publishers[codec];
    if (!publisher) {
      publisher = codec->open_publisher(participant);
      writers.push_back(publisher.get());
    }
    return *publisher;
  };
  for (const auto& topic : reader.header().topics) {
    const TopicCodec* codec = find_codec(codecs, topic.name);
    if (!codec) problems << "header: '" << topic.name << "' is not an fsnav topic; its lines will be skipped\n";
    else if (wanted.empty() || wanted.count(topic.name)) publisher_of(codec);
  }
  wait_for_readers(writers, options.discovery);

  ReplaySummary summary;
  const auto start = ReplayClock::now();
  while (auto recorded = reader.next()) {
    if (options.rate > 0 && !sleep_until(start + std::chrono::duration_cast<Clock::duration>(
                                                      std::chrono::duration<double>(recorded->t / options.rate))))
      break;
    publisher_of(recorded->codec).publish(*recorded->sample);
    ++summary.published[recorded->codec->name()];
  }
  for (auto& [codec, publisher] : publishers) publisher->wait_for_acks(2000ms);
  summary.malformed = reader.malformed();
  summary.torn_tail = reader.torn_tail();
  return summary;
}

RecordingInfo inspect(std::istream& in, std::ostream& problems) {
  const auto codecs = topic_codecs();
  RecordingReader reader(in, codecs, {}, problems);
  RecordingInfo info;
  info.header = reader.header();
  for (const auto& topic : info.header.topics) info.samples[topic.name] = 0;
  while (auto recorded = reader.next()) {
    info.duration_s = std::max(info.duration_s, recorded->t);
    ++info.samples[recorded->codec->name()];
  }
  info.malformed = reader.malformed();
  info.torn_tail = reader.torn_tail();
  return info;
}

std::string counts_text(const TopicCounts& counts) {
  std::string text;
  for (const auto& [topic, n] : counts) {
    if (n == 0) continue;
    text += (text.empty() ? "" : ", ") + topic + " " + std::to_string(n);
  }
  return text.empty() ? "none" : text;
}

}  // namespace fsnav::spy
