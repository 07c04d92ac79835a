#pragma once
// Readers of several topics with one waitset over all of them: the recorders and the bridge
// sleep until any topic has data. `Tap` is TopicTap (JSON) or SerializedTap (bytes).
#include <dds/dds.h>

#include <chrono>
#include <memory>
#include <vector>

#include "fsnav/common/dds/entity.hpp"
#include "fsnav/common/dds/participant.hpp"
#include "fsnav/common/dds/sample.hpp"
#include "fsnav/spy/topic_codec.hpp"

namespace fsnav::spy {

template <class Tap>
class TapSet {
 public:
  // `open(codec)` makes the tap of one topic.
  template <class Open>
  TapSet(const dds::Participant& participant, const std::vector<const TopicCodec*>& codecs, Open open)
      : waitset_(dds::check(dds_create_waitset(participant.handle()), "dds_create_waitset")) {
    for (const TopicCodec* codec : codecs) {
      std::unique_ptr<Tap> tap = open(*codec);
      dds::Entity condition(dds::check(dds_create_readcondition(tap->reader(), DDS_ANY_STATE), "readcondition"));
      dds::check(dds_waitset_attach(waitset_.handle(), condition.handle(), 0), "dds_waitset_attach");
      taps_.push_back({codec, std::move(tap), std::move(condition)});
    }
  }
  // Waits up to `timeout` for data, then calls `each(codec, sample)` for everything available.
  template <class F>
  void drain(std::chrono::milliseconds timeout, F each) {
    if (dds_waitset_wait(waitset_.handle(), nullptr, 0, DDS_MSECS(timeout.count())) <= 0) return;
    take_all(each);
  }
  // Takes what is there without waiting (the last take before a recorder stops).
  template <class F>
  void take_all(F each) {
    for (auto& entry : taps_)
      for (auto& sample : entry.tap->take()) each(*entry.codec, sample);
  }

 private:
  struct Entry {
    const TopicCodec* codec;
    std::unique_ptr<Tap> tap;
    dds::Entity condition;  // declared after its reader, so deleted before it
  };
  dds::Entity waitset_;
  std::vector<Entry> taps_;
};

}  // namespace fsnav::spy
