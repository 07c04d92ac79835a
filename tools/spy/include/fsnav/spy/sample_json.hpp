#pragma once
// Any fsnav sample as JSON, through the field lists of common/msg_fields.hpp.
//   Payloads::Summarised (echo): images and depth as {"bytes": n} / {"count": n}.
//   Payloads::Full (recordings): everything, octet sequences as base64 text; sample_reader.hpp
//   reads that form back.
// Non-finite floating-point values are written as "nan", "inf", "-inf" (JSON has no such numbers).
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>
#include <type_traits>

#include "fsnav/common/base64.hpp"
#include "fsnav/common/msg_fields.hpp"

namespace fsnav::spy {

enum class Payloads { Summarised, Full };

template <Payloads kPayloads>
class JsonWriter {
 public:
  // Summarised: sequences of numbers longer than this are counted, not listed.
  static constexpr uint32_t kMaxListed = 32;

  explicit JsonWriter(nlohmann::json& out) : out_(out) {}

  template <class T>
  void operator()(const T& a, const T&, const char* name) {
    out_[name] = value_of(a);
  }

  template <class T>
  static nlohmann::json value_of(const T& v) {
    if constexpr (std::is_same_v<T, bool>) {
      return v;
    } else if constexpr (std::is_enum_v<T>) {
      return static_cast<int>(v);
    } else if constexpr (std::is_floating_point_v<T>) {
      if (std::isfinite(v)) return v;
      return std::isnan(v) ? "nan" : (v > 0 ? "inf" : "-inf");
    } else if constexpr (std::is_arithmetic_v<T>) {
      return v;
    } else if constexpr (std::is_array_v<T>) {
      return std::string(v);
    } else if constexpr (std::is_same_v<T, char*>) {
      return v ? std::string(v) : std::string();
    } else if constexpr (msg::is_sequence<T>::value) {
      return sequence_of(v);
    } else {
      nlohmann::json object = nlohmann::json::object();
      JsonWriter inner(object);
      T& mutable_v = const_cast<T&>(v);  // visit() takes non-const references; nothing is written
      visit(mutable_v, mutable_v, inner);
      return object;
    }
  }

 private:
  template <class Seq>
  static nlohmann::json sequence_of(const Seq& seq) {
    using Elem = std::remove_pointer_t<decltype(seq._buffer)>;
    if constexpr (std::is_same_v<Elem, uint8_t>) {
      if constexpr (kPayloads == Payloads::Full) return base64_encode(seq._buffer, seq._length);
      else return nlohmann::json{{"bytes", seq._length}};
    } else {
      if constexpr (std::is_arithmetic_v<Elem> && kPayloads == Payloads::Summarised) {
        if (seq._length > kMaxListed) return nlohmann::json{{"count", seq._length}};
      }
      nlohmann::json list = nlohmann::json::array();
      for (uint32_t i = 0; i < seq._length; ++i) list.push_back(value_of(seq._buffer[i]));
      return list;
    }
  }

  nlohmann::json& out_;
};

// The summarised form `fsnav-spy echo` prints.
template <class T>
nlohmann::json to_json(const T& sample) {
  return JsonWriter<Payloads::Summarised>::value_of(sample);
}

// The whole sample, as recordings hold it.
template <class T>
nlohmann::json to_full_json(const T& sample) {
  return JsonWriter<Payloads::Full>::value_of(sample);
}

}  // namespace fsnav::spy
