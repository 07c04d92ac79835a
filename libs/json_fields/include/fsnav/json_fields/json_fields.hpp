#pragma once
// Typed reads of the fields of a JSON document. Every failure throws FieldError with a
// message of one shape:
//   <where>: field '<path>' <problem>, got <value>
// where <where> is the file, or "<file>:<line>" for a JSON Lines file, and <path> the
// field's dotted path with array indices (floors[1].origin_m). The formats' own rules
// (ranges between fields, cross-references) are written by each reader with fail().
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fsnav::json_fields {

class FieldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses `text` as one JSON object: "<where>: not valid JSON (...)" or
// "<where>: <what> must be a JSON object, got ..." otherwise.
nlohmann::json parse_object(const std::string& text, const std::string& where, const std::string& what);

// A JSON value, where its document is and its path within it. Holds a reference to the
// value: the document outlives it.
class Field {
 public:
  Field(const nlohmann::json& value, std::string where, std::string path = "");

  // Members of an object (the value must be one).
  bool has(const std::string& key) const;
  Field operator[](const std::string& key) const;              // "is missing"
  std::optional<Field> optional(const std::string& key) const;  // empty when absent

  // Elements of an array: "must be an array".
  std::vector<Field> items() const;

  std::string text() const;            // "must be a string"
  std::string non_empty_text() const;  // "must be a non-empty string"
  // One of `allowed`: "must be \"a\", \"b\" or \"c\"".
  std::string one_of(const std::vector<std::string>& allowed) const;
  bool boolean() const;  // "must be true or false"
  // A finite number: "must be a number"; with bounds, "must lie in [min, max]".
  double number() const;
  double number(double min, double max) const;
  double positive() const;  // "must be > 0"
  // An integer: "must be an integer"; with bounds, "must lie in [min, max]".
  long long integer(long long min, long long max) const;
  int integer() const;  // within int's range
  long count() const;   // "must be a non-negative integer"
  unsigned long long unsigned_integer() const;  // "must be a non-negative integer"
  // Exactly `size` finite numbers: "must be <shape> (<size> finite numbers)".
  std::vector<double> numbers(size_t size, const std::string& shape) const;

  bool is_null() const { return value_.is_null(); }
  const nlohmann::json& value() const { return value_; }
  const std::string& path() const { return path_; }
  const std::string& where() const { return where_; }

  // Throws "<where>: field '<path>' <problem>" (or "<where>: <problem>" for the document).
  [[noreturn]] void fail(const std::string& problem) const;
  // fail(problem + ", got " + the value, shortened).
  [[noreturn]] void fail_got(const std::string& problem) const;

 private:
  const nlohmann::json& value_;
  std::string where_;
  std::string path_;
};

}  // namespace fsnav::json_fields
