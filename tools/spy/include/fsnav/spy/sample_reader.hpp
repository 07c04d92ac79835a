#pragma once
// The inverse of sample_json.hpp's full writer: any fsnav sample from JSON, field by field
// through the visit() lists of common/msg_fields.hpp, with the IDL's limits checked (the
// bounds and enum ranges come from the type's descriptor, see idl_ops.hpp). Every problem
// throws SampleError naming the field path ("detections[2].category: ...").
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "fsnav/common/base64.hpp"
#include "fsnav/common/dds/sample.hpp"
#include "fsnav/common/msg_fields.hpp"
#include "fsnav/spy/idl_ops.hpp"

namespace fsnav::spy {

class SampleError : public std::runtime_error {
 public:
  SampleError(const std::string& path, const std::string& problem) : std::runtime_error(path + ": " + problem) {}
};

namespace reading {

inline std::string mistyped(const char* expected, const nlohmann::json& value) {
  return std::string("expected ") + expected + ", got " + value.type_name();
}

template <class T>
T integer_of(const nlohmann::json& value, const std::string& path) {
  if (!value.is_number_integer()) throw SampleError(path, mistyped("an integer", value));
  const bool fits = value.is_number_unsigned()
                        ? value.get<uint64_t>() <= static_cast<uint64_t>(std::numeric_limits<T>::max())
                        : std::in_range<T>(value.get<int64_t>());
  if (!fits)
    throw SampleError(path, value.dump() + " is out of range [" + std::to_string(std::numeric_limits<T>::min()) +
                                ", " + std::to_string(std::numeric_limits<T>::max()) + "]");
  return value.is_number_unsigned() ? static_cast<T>(value.get<uint64_t>()) : static_cast<T>(value.get<int64_t>());
}

template <class T>
T floating_of(const nlohmann::json& value, const std::string& path) {
  if (value.is_string()) {  // the writer's spelling of non-finite values
    const auto& text = value.get_ref<const std::string&>();
    if (text == "nan") return std::numeric_limits<T>::quiet_NaN();
    if (text == "inf") return std::numeric_limits<T>::infinity();
    if (text == "-inf") return -std::numeric_limits<T>::infinity();
  }
  if (!value.is_number()) throw SampleError(path, mistyped("a number (or \"nan\", \"inf\", \"-inf\")", value));
  const double d = value.get<double>();
  if (std::abs(d) > std::numeric_limits<T>::max())
    throw SampleError(path, value.dump() + " is out of range for a " + std::to_string(sizeof(T) * 8) + "-bit float");
  return static_cast<T>(d);
}

inline const std::string& string_of(const nlohmann::json& value, const std::string& path) {
  if (!value.is_string()) throw SampleError(path, mistyped("a string", value));
  return value.get_ref<const std::string&>();
}

// Fills one struct from a JSON object: called by visit() once per field.
class StructReader {
 public:
  StructReader(const nlohmann::json& object, const void* base, const uint32_t* ops, std::string path)
      : object_(object), base_(static_cast<const char*>(base)), ops_(ops), path_(std::move(path)) {}

  template <class T>
  void operator()(T& field, T&, const char* name) {
    const std::string path = path_.empty() ? name : path_ + "." + name;
    const auto member = object_.find(name);
    if (member == object_.end()) throw SampleError(path, "missing");
    fields_.push_back(name);
    const size_t offset = static_cast<size_t>(reinterpret_cast<const char*>(&field) - base_);
    const auto ops = field_at(ops_, offset);
    if (!ops) throw std::logic_error(path + ": msg_fields.hpp is out of step with the IDL (no field at this offset)");
    read(field, *member, *ops, path);
  }

  // Fills `sample` (a struct) from `value`, rejecting unknown members.
  template <class T>
  static void read_struct(T& sample, const nlohmann::json& value, const uint32_t* ops, const std::string& path) {
    if (!value.is_object()) throw SampleError(path.empty() ? "sample" : path, mistyped("an object", value));
    StructReader reader(value, &sample, ops, path);
    visit(sample, sample, reader);
    if (reader.fields_.size() != field_count(ops))  // a field the writer never wrote either
      throw std::logic_error((path.empty() ? std::string("sample") : path) +
                             ": msg_fields.hpp lists fewer fields than the IDL has");
    if (reader.fields_.size() != value.size()) reader.reject_unknown_member();
  }

 private:
  template <class T>
  static void read(T& field, const nlohmann::json& value, const FieldOps& ops, const std::string& path) {
    if constexpr (std::is_same_v<T, bool>) {
      if (!value.is_boolean()) throw SampleError(path, mistyped("a boolean", value));
      field = value.get<bool>();
    } else if constexpr (std::is_enum_v<T>) {
      const auto n = integer_of<int32_t>(value, path);
      if (n < 0 || static_cast<uint32_t>(n) > ops.enum_max)
        throw SampleError(path, "enum value " + std::to_string(n) + " is out of range [0, " +
                                    std::to_string(ops.enum_max) + "]");
      field = static_cast<T>(n);
    } else if constexpr (std::is_floating_point_v<T>) {
      field = floating_of<T>(value, path);
    } else if constexpr (std::is_arithmetic_v<T>) {
      field = integer_of<T>(value, path);
    } else if constexpr (std::is_array_v<T>) {
      const auto& text = string_of(value, path);
      if (text.size() >= std::extent_v<T>)
        throw SampleError(path, "string of " + std::to_string(text.size()) + " characters exceeds the bound of " +
                                    std::to_string(std::extent_v<T> - 1));
      dds::assign(field, text);
    } else if constexpr (std::is_same_v<T, char*>) {
      dds::assign(field, string_of(value, path));
    } else if constexpr (msg::is_sequence<T>::value) {
      read_sequence(field, value, ops, path);
    } else {
      read_struct(field, value, ops.struct_ops, path);
    }
  }

  template <class Seq>
  static void read_sequence(Seq& seq, const nlohmann::json& value, const FieldOps& ops, const std::string& path) {
    using Elem = std::remove_pointer_t<decltype(seq._buffer)>;
    if constexpr (std::is_same_v<Elem, uint8_t>) {
      const auto bytes = base64_decode(string_of(value, path));
      if (!bytes) throw SampleError(path, "not base64");
      check_bound(bytes->size(), ops, path);
      dds::assign_sequence(seq, *bytes);
    } else {
      if (!value.is_array()) throw SampleError(path, mistyped("an array", value));
      check_bound(value.size(), ops, path);
      dds::resize_sequence(seq, value.size());
      const FieldOps element{ops.element_type, 0, 0, ops.enum_max, ops.struct_ops};
      for (uint32_t i = 0; i < seq._length; ++i)
        read(seq._buffer[i], value[i], element, path + "[" + std::to_string(i) + "]");
    }
  }

  static void check_bound(size_t size, const FieldOps& ops, const std::string& path) {
    if (ops.sequence_bound > 0 && size > ops.sequence_bound)
      throw SampleError(path, std::to_string(size) + " elements exceed the bound of " +
                                  std::to_string(ops.sequence_bound));
  }

  // Called when the object has more members than the struct has fields: names the first stranger.
  void reject_unknown_member() const {
    for (const auto& [key, value] : object_.items()) {
      (void)value;
      if (std::find(fields_.begin(), fields_.end(), key) == fields_.end())
        throw SampleError(path_.empty() ? key : path_ + "." + key, "is not a field of this type");
    }
  }

  const nlohmann::json& object_;
  const char* base_;
  const uint32_t* ops_;
  std::string path_;
  std::vector<std::string_view> fields_;  // the names visited so far
};

}  // namespace reading

// Fills a zeroed sample (a fresh dds::Sample<T>) from the JSON `sample_json.hpp` writes in full.
template <class T>
void from_json(const nlohmann::json& value, T& sample) {
  reading::StructReader::read_struct(sample, value, dds::TypeDescriptor<T>::get()->m_ops, "");
}

}  // namespace fsnav::spy
