#pragma once
// Typed data reader. take() returns owned samples with valid data only; an optional
// callback reports matched writers whose liveliness was lost (a killed peer is noticed
// within one lease).
#include <chrono>
#include <functional>
#include <memory>
#include <vector>

#include "fsnav/common/dds/topic.hpp"
#include "fsnav/common/wait.hpp"

namespace fsnav::dds {

template <class T>
struct Received {
  Sample<T> data;
  dds_sample_info_t info;
};

// Called from a DDS thread with the number of writers that just lost liveliness.
using WriterLostCallback = std::function<void(uint32_t lost, uint32_t still_alive)>;
// Called from the DDS receive thread when data arrives. Taking and answering right there
// saves a thread hand-off per sample (what ddsperf's default listener mode does); keep it short.
using DataCallback = std::function<void()>;

struct ReaderCallbacks {
  WriterLostCallback on_writer_lost;
  DataCallback on_data;
};

namespace internal {
struct ReaderListenerState {
  ReaderCallbacks callbacks;
};
void on_liveliness_changed(dds_entity_t reader, const dds_liveliness_changed_status_t status, void* arg);
void on_data_available(dds_entity_t reader, void* arg);
}  // namespace internal

template <class T>
class Reader {
 public:
  Reader(const Participant& participant, const TopicSpec<T>& spec, WriterLostCallback on_writer_lost = {})
      : Reader(participant, spec, ReaderCallbacks{std::move(on_writer_lost), {}}) {}

  Reader(const Participant& participant, const TopicSpec<T>& spec, ReaderCallbacks callbacks)
      : topic_(participant, spec), listener_state_(std::make_unique<internal::ReaderListenerState>()) {
    Qos qos(spec.qos);
    dds_listener_t* listener = nullptr;
    if (callbacks.on_writer_lost || callbacks.on_data) {
      listener = dds_create_listener(listener_state_.get());
      if (callbacks.on_writer_lost) dds_lset_liveliness_changed(listener, internal::on_liveliness_changed);
      if (callbacks.on_data) dds_lset_data_available(listener, internal::on_data_available);
      listener_state_->callbacks = std::move(callbacks);
    }
    const dds_entity_t handle = dds_create_reader(participant.handle(), topic_.handle(), qos.get(), listener);
    if (listener) dds_delete_listener(listener);
    entity_ = Entity(check(handle, spec.name));
  }

  // Takes up to `max` samples; only those with valid data are returned.
  std::vector<Received<T>> take(size_t max = 16) {
    std::vector<Received<T>> out;
    std::vector<Sample<T>> buffers(max);
    std::vector<void*> pointers(max);
    std::vector<dds_sample_info_t> infos(max);
    for (size_t i = 0; i < max; ++i) pointers[i] = buffers[i].get();
    const dds_return_t n = dds_take(entity_.handle(), pointers.data(), infos.data(), max,
                                    static_cast<uint32_t>(max));
    check(n, topic_.spec().name);
    for (dds_return_t i = 0; i < n; ++i) {
      if (infos[i].valid_data) out.push_back(Received<T>{std::move(buffers[i]), infos[i]});
    }
    return out;
  }

  // Takes one sample into `into`, reusing its buffers (no allocation once they are large
  // enough: the hot-path form). False when nothing with valid data was available.
  bool take_into(Sample<T>& into, dds_sample_info_t* info = nullptr) {
    for (;;) {
      void* pointer = into.get();
      dds_sample_info_t sample_info;
      const dds_return_t n = dds_take(entity_.handle(), &pointer, &sample_info, 1, 1);
      check(n, topic_.spec().name);
      if (n == 0) return false;
      if (sample_info.valid_data) {
        if (info) *info = sample_info;
        return true;
      }
    }
  }

  // Takes everything available, one sample at a time: a buffer (dds_alloc'd, freed through
  // the type's ops) for each sample and one more, not 32 for every call as take(32) would
  // allocate and free (a service polls several readers per step, most of them empty).
  std::vector<Received<T>> take_all() {
    std::vector<Received<T>> out;
    for (;;) {
      Received<T> r{};
      void* pointer = r.data.get();
      const dds_return_t n = dds_take(entity_.handle(), &pointer, &r.info, 1, 1);
      check(n, topic_.spec().name);
      if (n == 0) return out;
      if (r.info.valid_data) out.push_back(std::move(r));
    }
  }

  // Blocks until data is available or the timeout passes; true when data is there.
  bool wait(std::chrono::milliseconds timeout) {
    if (!waitset_) {
      // Created on first use: a reader served by a callback pays nothing for it.
      waitset_ = Entity(check(dds_create_waitset(dds_get_participant(entity_.handle())), "dds_create_waitset"));
      condition_ = Entity(check(dds_create_readcondition(entity_.handle(), DDS_ANY_STATE), "dds_create_readcondition"));
      check(dds_waitset_attach(waitset_.handle(), condition_.handle(), 0), "dds_waitset_attach");
    }
    return dds_waitset_wait(waitset_.handle(), nullptr, 0, DDS_MSECS(timeout.count())) > 0;
  }

  uint32_t matched_writers() const {
    dds_subscription_matched_status_t status{};
    dds_get_subscription_matched_status(entity_.handle(), &status);
    return status.current_count;
  }

  // Writers currently alive (liveliness not lost).
  uint32_t alive_writers() const {
    dds_liveliness_changed_status_t status{};
    dds_get_liveliness_changed_status(entity_.handle(), &status);
    return status.alive_count;
  }

  bool wait_for_writers(uint32_t count, std::chrono::milliseconds timeout) const {
    return wait_until([&] { return matched_writers() >= count; }, timeout);
  }

  dds_entity_t handle() const { return entity_.handle(); }
  const char* topic_name() const { return topic_.spec().name; }

 private:
  Topic<T> topic_;
  std::unique_ptr<internal::ReaderListenerState> listener_state_;
  Entity entity_;
  // Declared after the reader so they are deleted before it.
  Entity waitset_;
  Entity condition_;
};

}  // namespace fsnav::dds
