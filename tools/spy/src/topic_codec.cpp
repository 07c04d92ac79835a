#include "fsnav/spy/topic_codec.hpp"

#include <algorithm>
#include <stdexcept>

#include "fsnav/common/dds/reader.hpp"
#include "fsnav/common/dds/writer.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/spy/sample_reader.hpp"

namespace fsnav::spy {

namespace {

template <class T>
struct Decoded final : DecodedSample {
  dds::Sample<T> sample;
};

// The tools' readers keep more history than the stack's own (same profile otherwise, so they
// match the same writers): a burst of Sensor samples (history 1 or 2) is recorded whole
// rather than overwritten before the recorder takes it, without back-pressure on the writers.
// The replayer's writers keep the topic's own depth: it is what a late joiner gets.
constexpr int32_t kTapDepth = 256;

template <class T>
dds::TopicSpec<T> deeper(const dds::TopicSpec<T>& spec) {
  return {spec.name, {spec.qos.profile, std::max(kTapDepth, spec.qos.depth)}};
}

template <class T>
class Tap final : public TopicTap {
 public:
  Tap(const dds::Participant& participant, const dds::TopicSpec<T>& spec, Payloads payloads)
      : reader_(participant, deeper(spec)), payloads_(payloads) {}
  dds_entity_t reader() const override { return reader_.handle(); }
  bool wait(std::chrono::milliseconds timeout) override { return reader_.wait(timeout); }
  std::vector<nlohmann::json> take() override {
    std::vector<nlohmann::json> out;
    for (auto& r : reader_.take_all())
      out.push_back(payloads_ == Payloads::Full ? to_full_json(*r.data) : to_json(*r.data));
    return out;
  }

 private:
  dds::Reader<T> reader_;
  Payloads payloads_;
};

template <class T>
class Publisher final : public TopicPublisher {
 public:
  Publisher(const dds::Participant& participant, const dds::TopicSpec<T>& spec) : writer_(participant, spec) {}
  void publish(const DecodedSample& sample) override { writer_.write(static_cast<const Decoded<T>&>(sample).sample); }
  uint32_t matched_readers() const override { return writer_.matched_readers(); }
  void wait_for_acks(std::chrono::milliseconds timeout) override {
    dds_wait_for_acks(writer_.handle(), DDS_MSECS(timeout.count()));
  }

 private:
  dds::Writer<T> writer_;
};

template <class T>
class SerializedTapOf final : public SerializedTap {
 public:
  SerializedTapOf(const dds::Participant& participant, const dds::TopicSpec<T>& spec)
      : reader_(participant, deeper(spec)) {}
  dds_entity_t reader() const override { return reader_.handle(); }
  std::vector<SerializedSample> take() override { return take_serialized(reader_.handle()); }

 private:
  dds::Reader<T> reader_;
};

template <class T>
class SerializedPublisherOf final : public SerializedPublisher {
 public:
  SerializedPublisherOf(const dds::Participant& participant, const dds::TopicSpec<T>& spec)
      : writer_(participant, spec), sertype_(participant.handle(), dds_get_topic(writer_.handle()), dds::Sample<T>().get()) {}
  bool publish(std::string_view cdr) override { return write_serialized(writer_.handle(), sertype_, cdr); }
  uint32_t matched_readers() const override { return writer_.matched_readers(); }
  void wait_for_acks(std::chrono::milliseconds timeout) override {
    dds_wait_for_acks(writer_.handle(), DDS_MSECS(timeout.count()));
  }

 private:
  dds::Writer<T> writer_;
  TopicSertype sertype_;
};

template <class T>
class Codec final : public TopicCodec {
 public:
  explicit Codec(const dds::TopicSpec<T>& spec)
      : spec_(spec), name_(spec.name), type_(dds::TypeDescriptor<T>::get()->m_typename) {}
  const std::string& name() const override { return name_; }
  const std::string& type() const override { return type_; }
  std::unique_ptr<DecodedSample> decode(const nlohmann::json& sample) const override {
    auto decoded = std::make_unique<Decoded<T>>();
    from_json(sample, *decoded->sample);
    return decoded;
  }
  std::unique_ptr<TopicTap> open_tap(const dds::Participant& participant, Payloads payloads) const override {
    return std::make_unique<Tap<T>>(participant, spec_, payloads);
  }
  std::unique_ptr<TopicPublisher> open_publisher(const dds::Participant& participant) const override {
    return std::make_unique<Publisher<T>>(participant, spec_);
  }
  std::unique_ptr<SerializedTap> open_serialized_tap(const dds::Participant& participant) const override {
    return std::make_unique<SerializedTapOf<T>>(participant, spec_);
  }
  std::unique_ptr<SerializedPublisher> open_serialized_publisher(const dds::Participant& participant) const override {
    return std::make_unique<SerializedPublisherOf<T>>(participant, spec_);
  }

 private:
  dds::TopicSpec<T> spec_;
  std::string name_;
  std::string type_;
};

template <class T>
std::unique_ptr<TopicCodec> codec_of(const dds::TopicSpec<T>& spec) {
  return std::make_unique<Codec<T>>(spec);
}

}  // namespace

std::vector<std::unique_ptr<TopicCodec>> topic_codecs() {
  std::vector<std::unique_ptr<TopicCodec>> codecs;
#define FSNAV_TOPIC_CODEC(spec) codecs.push_back(codec_of(topics::spec));
  FSNAV_FOR_EACH_TOPIC(FSNAV_TOPIC_CODEC)
#undef FSNAV_TOPIC_CODEC
  return codecs;
}

const TopicCodec* find_codec(const std::vector<std::unique_ptr<TopicCodec>>& codecs, const std::string& name) {
  for (const auto& codec : codecs)
    if (codec->name() == name) return codec.get();
  return nullptr;
}

std::vector<const TopicCodec*> select_codecs(const std::vector<std::unique_ptr<TopicCodec>>& codecs,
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

}  // namespace fsnav::spy
