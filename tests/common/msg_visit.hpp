#pragma once
// Filler gives each field of any IDL sample a distinct value and Comparer checks two
// samples field by field (sequences element by element), over common/msg_fields.hpp.
#include <gtest/gtest.h>

#include <string>
#include <type_traits>

#include "fsnav/common/msg_fields.hpp"

namespace fsnav_test {

template <class T>
constexpr bool is_leaf = std::is_arithmetic_v<T> || std::is_enum_v<T>;

using fsnav::msg::is_sequence;

// Gives every field a distinct, valid value; sequences get three elements.
struct Filler {
  unsigned counter = 1;

  template <class T>
  void operator()(T& a, T&, const char* name) {
    if constexpr (std::is_same_v<T, bool>) {
      a = true;
    } else if constexpr (std::is_enum_v<T>) {
      a = static_cast<T>(1);
    } else if constexpr (std::is_floating_point_v<T>) {
      a = static_cast<T>(counter++) + static_cast<T>(0.25);
    } else if constexpr (std::is_arithmetic_v<T>) {
      a = static_cast<T>(counter++ % 100 + 1);
    } else if constexpr (std::is_array_v<T>) {
      fsnav::dds::assign(a, std::string(name) + "-" + std::to_string(counter++));
    } else if constexpr (std::is_same_v<T, char*>) {
      fsnav::dds::assign(a, std::string("text of ") + name + " " + std::to_string(counter++));
    } else if constexpr (is_sequence<T>::value) {
      fsnav::dds::resize_sequence(a, 3);
      for (uint32_t i = 0; i < a._length; ++i) (*this)(a._buffer[i], a._buffer[i], name);
    } else {
      visit(a, a, *this);
    }
  }
};

// Expects two samples equal field by field; failures name the field path.
struct Comparer {
  std::string path;

  template <class T>
  void operator()(T& a, T& b, const char* name) {
    const std::string here = path + "." + name;
    if constexpr (is_leaf<T>) {
      EXPECT_EQ(a, b) << here;
    } else if constexpr (std::is_array_v<T>) {
      EXPECT_STREQ(a, b) << here;
    } else if constexpr (std::is_same_v<T, char*>) {
      EXPECT_STREQ(a, b) << here;
    } else if constexpr (is_sequence<T>::value) {
      ASSERT_EQ(a._length, b._length) << here;
      for (uint32_t i = 0; i < a._length; ++i) {
        Comparer inner{here + "[" + std::to_string(i) + "]"};
        inner(a._buffer[i], b._buffer[i], "");
      }
    } else {
      Comparer inner{here};
      visit(a, b, inner);
    }
  }
};

template <class T>
void fill(T& sample) {
  Filler filler;
  filler(sample, sample, "sample");
}

template <class T>
void expect_equal(T& expected, T& actual) {
  Comparer comparer{"sample"};
  comparer(expected, actual, "");
}

}  // namespace fsnav_test
