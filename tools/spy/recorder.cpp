#include "recorder.hpp"

#include <dds/dds.h>

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <memory>
#include <set>
#include <stdexcept>
#include <thread>

#include "fsnav/common/dds/entity.hpp"
#include "fsnav/common/dds/sample.hpp"
#include "fsnav/common/shutdown.hpp"
#include "fsnav/common/wait.hpp"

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

std::vector<const TopicCodec*> select(const std::vector<std::unique_ptr<TopicCodec>>& codecs,
                                      const std::vector<std::string>& names) {
  std::vector<const TopicCodec*> selected;
  if (names.empty()) {
    for (const auto& codec : codecs) selected.push_back(codec.get());
    return selected;
  }
  for (const auto& name : names) {
    const TopicCodec* codec = find_codec(codecs, name);
    if (!codec) throw std::invalid_argument("'" + name + "' is not an fsnav topic");
    if (std::find(selected.begin(), selected.end(), codec) == selected.end()) selected.push_back(codec);
  }
  return selected;
}

// The recorder's readers, with one waitset over all of them.
class TopicTaps {
 public:
  TopicTaps(const dds::Participant& participant, const std::vector<const TopicCodec*>& codecs)
      : waitset_(dds::check(dds_create_waitset(participant.handle()), "dds_create_waitset")) {
    for (const TopicCodec* codec : codecs) {
      auto tap = codec->open_tap(participant, Payloads::Full);
      dds::Entity condition(dds::check(dds_create_readcondition(tap->reader(), DDS_ANY_STATE), "readcondition"));
      dds::check(dds_waitset_attach(waitset_.handle(), condition.handle(), 0), "dds_waitset_attach");
      taps_.push_back({codec, std::move(tap), std::move(condition)});
    }
  }
  // Waits for data, then calls `each(topic name, sample)` for everything available.
  template <class F>
  void drain(std::chrono::milliseconds timeout, F each) {
    if (dds_waitset_wait(waitset_.handle(), nullptr, 0, DDS_MSECS(timeout.count())) <= 0) return;
    for (auto& entry : taps_)
      for (auto& sample : entry.tap->take()) each(entry.codec->name(), sample);
  }

 private:
  struct Entry {
    const TopicCodec* codec;
    std::unique_ptr<TopicTap> tap;
    dds::Entity condition;  // declared after its reader, so deleted before it
  };
  dds::Entity waitset_;
  std::vector<Entry> taps_;
};

// Sleeps until `deadline` in short steps, so that Ctrl-C is honoured; false on shutdown.
bool sleep_until(Clock::time_point deadline) {
  while (Clock::now() < deadline) {
    if (ShutdownSignal::requested()) return false;
    std::this_thread::sleep_for(std::min<Clock::duration>(deadline - Clock::now(), 50ms));
  }
  return !ShutdownSignal::requested();
}

// Waits until every publisher has a reader (or the timeout), then a little longer: a writer
// that sees its reader does not mean the reader has seen the writer yet, and a volatile
// sample sent before that is lost.
void wait_for_readers(const std::map<const TopicCodec*, std::unique_ptr<TopicPublisher>>& publishers,
                      std::chrono::milliseconds timeout) {
  const bool all = wait_until(
      [&] {
        return ShutdownSignal::requested() ||
               std::all_of(publishers.begin(), publishers.end(), [](const auto& p) { return p.second->matched_readers() > 0; });
      },
      timeout);
  if (all) sleep_until(Clock::now() + 200ms);
}

}  // namespace

TopicCounts record(const dds::Participant& participant, const RecordOptions& options, std::ostream& out) {
  const auto codecs = topic_codecs();
  const auto selected = select(codecs, options.topics);
  RecordingHeader header{static_cast<int>(participant.domain()), utc_now(), {}};
  for (const TopicCodec* codec : selected) header.topics.push_back({codec->name(), codec->type()});
  out << header_line(header) << "\n" << std::flush;

  TopicTaps taps(participant, selected);
  TopicCounts counts;
  for (const TopicCodec* codec : selected) counts[codec->name()] = 0;
  const auto start = Clock::now();
  const auto done = [&] {
    return ShutdownSignal::requested() || (options.duration_s > 0 && seconds_since(start) >= options.duration_s);
  };
  while (!done()) {
    taps.drain(100ms, [&](const std::string& topic, const nlohmann::json& sample) {
      out << sample_line(seconds_since(start), topic, sample) << "\n";
      ++counts[topic];
    });
    out.flush();  // a killed recorder leaves whole lines, at most the last one torn
  }
  return counts;
}

ReplaySummary replay(const dds::Participant& participant, std::istream& in, const ReplayOptions& options,
                     std::ostream& problems) {
  const auto codecs = topic_codecs();
  const std::set<std::string> wanted(options.topics.begin(), options.topics.end());
  RecordingReader reader(in, codecs, wanted, problems);

  std::map<const TopicCodec*, std::unique_ptr<TopicPublisher>> publishers;
  auto publisher_of = [&](const TopicCodec* codec) -> TopicPublisher& {
    auto& publisher = publishers[codec];
    if (!publisher) publisher = codec->open_publisher(participant);
    return *publisher;
  };
  for (const auto& topic : reader.header().topics) {
    const TopicCodec* codec = find_codec(codecs, topic.name);
    if (!codec) problems << "header: '" << topic.name << "' is not an fsnav topic; its lines will be skipped\n";
    else if (wanted.empty() || wanted.count(topic.name)) publisher_of(codec);
  }
  wait_for_readers(publishers, options.discovery);

  ReplaySummary summary;
  const auto start = Clock::now();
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
