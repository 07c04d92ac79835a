#include "fsnav/json_fields/json_fields.hpp"

#include <climits>
#include <cmath>
#include <utility>

namespace fsnav::json_fields {

using nlohmann::json;

namespace {

constexpr size_t kShownValue = 60;  // characters of a bad value a message shows

std::string shown(const json& value) {
  std::string text = value.dump();
  if (text.size() > kShownValue) text = text.substr(0, kShownValue) + "...";
  return text;
}

std::string number_text(double x) { return json(x).dump(); }

}  // namespace

json parse_object(const std::string& text, const std::string& where, const std::string& what) {
  json document;
  try {
    document = json::parse(text);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number like 1e400
    throw FieldError(where + ": not valid JSON (" + e.what() + ")");
  }
  if (!document.is_object()) throw FieldError(where + ": " + what + " must be a JSON object, got " + shown(document));
  return document;
}

Field::Field(const json& value, std::string where, std::string path)
    : value_(value), where_(std::move(where)), path_(std::move(path)) {}

void Field::fail(const std::string& problem) const {
  if (path_.empty()) throw FieldError(where_ + ": " + problem);
  throw FieldError(where_ + ": field '" + path_ + "' " + problem);
}

void Field::fail_got(const std::string& problem) const { fail(problem + ", got " + shown(value_)); }

bool Field::has(const std::string& key) const { return value_.is_object() && value_.contains(key); }

Field Field::operator[](const std::string& key) const {
  if (!value_.is_object()) fail_got("must be a JSON object");
  const std::string path = path_.empty() ? key : path_ + "." + key;
  const auto it = value_.find(key);
  if (it == value_.end()) Field(value_, where_, path).fail("is missing");
  return Field(*it, where_, path);
}

std::optional<Field> Field::optional(const std::string& key) const {
  if (!has(key)) return std::nullopt;
  return (*this)[key];
}

std::vector<Field> Field::items() const {
  if (!value_.is_array()) fail_got("must be an array");
  std::vector<Field> out;
  for (size_t i = 0; i < value_.size(); ++i) out.emplace_back(value_[i], where_, path_ + "[" + std::to_string(i) + "]");
  return out;
}

std::string Field::text() const {
  if (!value_.is_string()) fail_got("must be a string");
  return value_.get<std::string>();
}

std::string Field::non_empty_text() const {
  if (!value_.is_string() || value_.get<std::string>().empty()) fail_got("must be a non-empty string");
  return value_.get<std::string>();
}

std::string Field::one_of(const std::vector<std::string>& allowed) const {
  const std::string value = text();
  for (const auto& a : allowed)
    if (value == a) return value;
  std::string list;
  for (size_t i = 0; i < allowed.size(); ++i)
    list += (i == 0 ? "" : i + 1 == allowed.size() ? " or " : ", ") + json(allowed[i]).dump();
  fail_got("must be " + list);
}

bool Field::boolean() const {
  if (!value_.is_boolean()) fail_got("must be true or false");
  return value_.get<bool>();
}

double Field::number() const {
  if (!value_.is_number() || !std::isfinite(value_.get<double>())) fail_got("must be a number");
  return value_.get<double>();
}

double Field::number(double min, double max) const {
  const double x = number();
  if (!(x >= min && x <= max)) fail_got("must lie in [" + number_text(min) + ", " + number_text(max) + "]");
  return x;
}

double Field::positive() const {
  const double x = number();
  if (!(x > 0)) fail_got("must be > 0");
  return x;
}

long long Field::integer(long long min, long long max) const {
  if (!value_.is_number_integer() || (value_.is_number_unsigned() && value_.get<unsigned long long>() > LLONG_MAX))
    fail_got("must be an integer");
  const long long x = value_.get<long long>();
  if (x < min || x > max) fail_got("must lie in [" + std::to_string(min) + ", " + std::to_string(max) + "]");
  return x;
}

int Field::integer() const { return static_cast<int>(integer(INT_MIN, INT_MAX)); }

unsigned long long Field::unsigned_integer() const {
  if (!value_.is_number_unsigned() && !(value_.is_number_integer() && value_.get<long long>() >= 0))
    fail_got("must be a non-negative integer");
  return value_.get<unsigned long long>();
}

long Field::count() const {
  const unsigned long long x = unsigned_integer();
  if (x > static_cast<unsigned long long>(LONG_MAX)) fail_got("must be a non-negative integer below 2^63");
  return static_cast<long>(x);
}

std::vector<double> Field::numbers(size_t size, const std::string& shape) const {
  bool ok = value_.is_array() && value_.size() == size;
  for (size_t i = 0; ok && i < size; ++i) ok = value_[i].is_number() && std::isfinite(value_[i].get<double>());
  if (!ok) fail_got("must be " + shape + " (" + std::to_string(size) + " finite numbers)");
  std::vector<double> out;
  for (const auto& v : value_) out.push_back(v.get<double>());
  return out;
}

}  // namespace fsnav::json_fields
