#pragma once
// Every fsnav topic behind one type-erased interface, for the tools that move samples of any
// topic between DDS and JSON (echo, hz, the recorder and the replayer).
#include <dds/dds.h>

#include <chrono>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fsnav/common/dds/participant.hpp"
#include "fsnav/spy/sample_json.hpp"
#include "fsnav/spy/serialized_samples.hpp"

namespace fsnav::spy {

// A sample decoded from JSON, ready to publish on its topic.
class DecodedSample {
 public:
  virtual ~DecodedSample() = default;
};

// Reads one topic as JSON samples (fsnav-spy echo and hz, the recorder).
class TopicTap {
 public:
  virtual ~TopicTap() = default;
  virtual dds_entity_t reader() const = 0;
  // True when data came within `timeout`.
  virtual bool wait(std::chrono::milliseconds timeout) = 0;
  virtual std::vector<nlohmann::json> take() = 0;
};

// Reads one topic's samples as serialized bytes (the MCAP recorder, the Foxglove bridge).
class SerializedTap {
 public:
  virtual ~SerializedTap() = default;
  virtual dds_entity_t reader() const = 0;
  virtual std::vector<SerializedSample> take() = 0;
};

// A writer of the replayer, whatever form its samples come in.
class ReplayWriter {
 public:
  virtual ~ReplayWriter() = default;
  virtual uint32_t matched_readers() const = 0;
  // Waits until every matched reliable reader has acknowledged what was written.
  virtual void wait_for_acks(std::chrono::milliseconds timeout) = 0;
};

// Writes one topic for the replayer of JSON recordings.
class TopicPublisher : public ReplayWriter {
 public:
  // `sample` must come from the same topic's decode().
  virtual void publish(const DecodedSample& sample) = 0;
};

// Writes serialized samples on one topic as they are (the replayer of MCAP recordings).
class SerializedPublisher : public ReplayWriter {
 public:
  // False when `cdr` is not a valid serialized sample of the topic's type.
  virtual bool publish(std::string_view cdr) = 0;
};

class TopicCodec {
 public:
  virtual ~TopicCodec() = default;
  virtual const std::string& name() const = 0;
  virtual const std::string& type() const = 0;  // the DDS type name, e.g. fsnav::msg::Observation
  // Throws SampleError (sample_reader.hpp) naming the field path.
  virtual std::unique_ptr<DecodedSample> decode(const nlohmann::json& sample) const = 0;
  // The reader and writer use the topic's own QoS profile, so they match the stack's (and a
  // transient-local topic hands the reader its history).
  virtual std::unique_ptr<TopicTap> open_tap(const dds::Participant& participant, Payloads payloads) const = 0;
  virtual std::unique_ptr<TopicPublisher> open_publisher(const dds::Participant& participant) const = 0;
  virtual std::unique_ptr<SerializedTap> open_serialized_tap(const dds::Participant& participant) const = 0;
  virtual std::unique_ptr<SerializedPublisher> open_serialized_publisher(const dds::Participant& participant) const = 0;
};

// One codec per topic of common/topics.hpp, in FSNAV_FOR_EACH_TOPIC order.
std::vector<std::unique_ptr<TopicCodec>> topic_codecs();

// The codec of `name` in `codecs`, or nullptr.
const TopicCodec* find_codec(const std::vector<std::unique_ptr<TopicCodec>>& codecs, const std::string& name);

// The codecs of `names` (each once, in that order); all of them when `names` is empty.
// Throws std::invalid_argument for a name that is not an fsnav topic.
std::vector<const TopicCodec*> select_codecs(const std::vector<std::unique_ptr<TopicCodec>>& codecs,
                                             const std::vector<std::string>& names);

}  // namespace fsnav::spy
