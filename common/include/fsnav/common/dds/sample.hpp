#pragma once
// Owning holders for idlc-generated C samples, and helpers to fill their fields.
#include <dds/dds.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace fsnav::dds {

// Maps a generated C struct to its topic descriptor; specialised by FSNAV_DDS_TYPE.
template <class T>
struct TypeDescriptor;

#define FSNAV_DDS_TYPE(T)                                                \
  template <>                                                            \
  struct fsnav::dds::TypeDescriptor<T> {                                 \
    static const dds_topic_descriptor_t* get() { return &T##_desc; }     \
  }

// A heap sample whose contents (strings, sequences) are owned and freed with the sample.
// Everything stored into it must be allocated with dds_alloc (the helpers below do that).
template <class T>
class Sample {
 public:
  Sample() : data_(static_cast<T*>(dds_alloc(sizeof(T)))) {}
  ~Sample() { release(); }
  Sample(Sample&& other) noexcept : data_(std::exchange(other.data_, nullptr)) {}
  Sample& operator=(Sample&& other) noexcept {
    if (this != &other) {
      release();
      data_ = std::exchange(other.data_, nullptr);
    }
    return *this;
  }
  Sample(const Sample&) = delete;
  Sample& operator=(const Sample&) = delete;

  T* get() { return data_; }
  const T* get() const { return data_; }
  T* operator->() { return data_; }
  const T* operator->() const { return data_; }
  T& operator*() { return *data_; }
  const T& operator*() const { return *data_; }

 private:
  void release() {
    if (data_) dds_sample_free(data_, TypeDescriptor<T>::get(), DDS_FREE_ALL);
    data_ = nullptr;
  }
  T* data_;
};

// Copies text into a bounded string field (a char array), truncating at its bound.
template <size_t N>
void assign(char (&field)[N], std::string_view text) {
  const size_t n = std::min(text.size(), N - 1);
  std::memcpy(field, text.data(), n);
  field[n] = '\0';
}

// Replaces an unbounded string field.
inline void assign(char*& field, std::string_view text) {
  dds_free(field);
  field = static_cast<char*>(dds_alloc(text.size() + 1));
  std::memcpy(field, text.data(), text.size());
  field[text.size()] = '\0';
}

inline std::string_view view(const char* field) { return field ? std::string_view(field) : std::string_view(); }

// Replaces the contents of a generated sequence with trivially copyable elements.
template <class Seq, class Elem>
void assign_sequence(Seq& seq, const Elem* data, size_t count) {
  static_assert(std::is_trivially_copyable_v<Elem>);
  static_assert(sizeof(*seq._buffer) == sizeof(Elem));
  if (seq._release) dds_free(seq._buffer);
  seq._buffer = nullptr;
  seq._length = seq._maximum = 0;
  seq._release = true;
  if (count == 0) return;
  seq._buffer = static_cast<decltype(seq._buffer)>(dds_alloc(sizeof(Elem) * count));
  std::memcpy(seq._buffer, data, sizeof(Elem) * count);
  seq._length = seq._maximum = static_cast<uint32_t>(count);
}

template <class Seq, class Elem>
void assign_sequence(Seq& seq, const std::vector<Elem>& values) {
  assign_sequence(seq, values.data(), values.size());
}

// Allocates `count` zeroed elements for a sequence of structs that is filled in place.
template <class Seq>
void resize_sequence(Seq& seq, size_t count) {
  if (seq._release) dds_free(seq._buffer);
  seq._buffer = nullptr;
  seq._length = seq._maximum = 0;
  seq._release = true;
  if (count == 0) return;
  seq._buffer = static_cast<decltype(seq._buffer)>(dds_alloc(sizeof(*seq._buffer) * count));
  seq._length = seq._maximum = static_cast<uint32_t>(count);
}

// Iterates a generated sequence: for (auto& d : items(frame->detections)).
template <class Seq>
struct SequenceView {
  const Seq& seq;
  auto begin() const { return seq._buffer; }
  auto end() const { return seq._buffer + seq._length; }
  size_t size() const { return seq._length; }
  const auto& operator[](size_t i) const { return seq._buffer[i]; }
};
template <class Seq>
SequenceView<Seq> items(const Seq& seq) {
  return SequenceView<Seq>{seq};
}

// Throws with the DDS error text when a C call failed.
inline dds_entity_t check(dds_entity_t rc, const char* what) {
  if (rc < 0) throw std::runtime_error(std::string(what) + ": " + dds_strretcode(rc));
  return rc;
}

}  // namespace fsnav::dds
