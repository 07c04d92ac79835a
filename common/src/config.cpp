#include "fsnav/common/config.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

namespace fsnav {

namespace {
std::string join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ", ") + item;
  return out;
}

std::string show(const YAML::Node& value) {
  if (!value.IsDefined() || value.IsNull()) return "null";
  if (value.IsScalar()) return "'" + value.Scalar() + "'";
  YAML::Emitter out;
  out << YAML::Flow << value;
  return out.c_str();
}

std::string format_number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}
}  // namespace

Config::Config(YAML::Node node, std::string source, std::string prefix)
    : node_(std::move(node)), source_(std::move(source)), prefix_(std::move(prefix)) {}

Config Config::load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open the configuration file");
  std::stringstream text;
  text << in.rdbuf();
  return parse(text.str(), path);
}

Config Config::parse(const std::string& text, const std::string& source_name) {
  try {
    YAML::Node root = YAML::Load(text);
    if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);
    if (!root.IsMap()) throw ConfigError(source_name + ": the top level must be a mapping of keys to values");
    return Config(root, source_name, "");
  } catch (const YAML::Exception& e) {
    throw ConfigError(source_name + ": not valid YAML: " + e.what());
  }
}

std::string Config::path_of(const std::string& key) const { return prefix_.empty() ? key : prefix_ + "." + key; }

namespace {
// Walks a dotted key through nested mappings. Nodes are only copy-constructed, never
// assigned: yaml-cpp's assignment would rewrite the tree it points into.
YAML::Node lookup(const YAML::Node& node, const std::vector<std::string>& parts, size_t index) {
  if (index == parts.size()) return node;
  if (!node.IsMap()) return YAML::Node(YAML::NodeType::Undefined);
  const YAML::Node child = node[parts[index]];
  if (!child.IsDefined()) return child;
  return lookup(child, parts, index + 1);
}
}  // namespace

YAML::Node Config::find(const std::string& key) const {
  std::vector<std::string> parts;
  std::stringstream stream(key);
  std::string part;
  while (std::getline(stream, part, '.')) parts.push_back(part);
  return lookup(node_, parts, 0);
}

bool Config::has(const std::string& key) const { return find(key).IsDefined(); }

YAML::Node Config::require(const std::string& key, const std::string& expected) const {
  YAML::Node value = find(key);
  if (!value.IsDefined()) {
    throw ConfigError(source_ + ": missing key '" + path_of(key) + "' (expected " + expected + ")");
  }
  return value;
}

void Config::fail(const std::string& key, const YAML::Node& value, const std::string& allowed) const {
  throw ConfigError(source_ + ": key '" + path_of(key) + "' = " + show(value) + ": " + allowed);
}

Config Config::section(const std::string& key) const {
  YAML::Node value = require(key, "a mapping");
  if (!value.IsMap()) fail(key, value, "expected a mapping");
  return Config(value, source_, path_of(key));
}

std::string Config::get_string(const std::string& key) const {
  YAML::Node value = require(key, "a string");
  if (!value.IsScalar()) fail(key, value, "expected a string");
  return value.Scalar();
}

std::string Config::get_string(const std::string& key, const std::string& fallback) const {
  return has(key) ? get_string(key) : fallback;
}

std::string Config::get_one_of(const std::string& key, const std::vector<std::string>& allowed) const {
  YAML::Node value = require(key, "one of " + join(allowed));
  if (value.IsScalar()) {
    for (const auto& option : allowed)
      if (value.Scalar() == option) return option;
  }
  fail(key, value, "allowed values are " + join(allowed));
}

std::string Config::get_one_of(const std::string& key, const std::vector<std::string>& allowed,
                               const std::string& fallback) const {
  return has(key) ? get_one_of(key, allowed) : fallback;
}

bool Config::get_bool(const std::string& key) const {
  YAML::Node value = require(key, "true or false");
  bool result = false;
  if (!value.IsScalar() || !YAML::convert<bool>::decode(value, result)) fail(key, value, "expected true or false");
  return result;
}

bool Config::get_bool(const std::string& key, bool fallback) const { return has(key) ? get_bool(key) : fallback; }

int Config::get_int32(const std::string& key, int min, int max) const {
  return static_cast<int>(get_int(key, min, max));
}

long long Config::get_int(const std::string& key, long long min, long long max) const {
  const std::string range = "[" + std::to_string(min) + ", " + std::to_string(max) + "]";
  YAML::Node value = require(key, "an integer in " + range);
  long long result = 0;
  if (!value.IsScalar() || !YAML::convert<long long>::decode(value, result)) fail(key, value, "expected an integer");
  if (result < min || result > max) fail(key, value, "allowed range is " + range);
  return result;
}

long long Config::get_int(const std::string& key, long long min, long long max, long long fallback) const {
  return has(key) ? get_int(key, min, max) : fallback;
}

double Config::get_double(const std::string& key, double min, double max) const {
  const std::string range = "[" + format_number(min) + ", " + format_number(max) + "]";
  YAML::Node value = require(key, "a number in " + range);
  double result = 0;
  if (!value.IsScalar() || !YAML::convert<double>::decode(value, result) || !std::isfinite(result)) {
    fail(key, value, "expected a number");
  }
  if (result < min || result > max) fail(key, value, "allowed range is " + range);
  return result;
}

double Config::get_double(const std::string& key, double min, double max, double fallback) const {
  return has(key) ? get_double(key, min, max) : fallback;
}

std::vector<std::string> Config::get_string_list(const std::string& key) const {
  YAML::Node value = require(key, "a list of strings");
  if (!value.IsSequence()) fail(key, value, "expected a list of strings");
  std::vector<std::string> out;
  for (const auto& item : value) {
    if (!item.IsScalar()) fail(key, value, "expected a list of strings");
    out.push_back(item.Scalar());
  }
  return out;
}

std::vector<double> Config::get_double_list(const std::string& key, double min, double max) const {
  YAML::Node value = require(key, "a list of numbers");
  if (!value.IsSequence()) fail(key, value, "expected a list of numbers");
  std::vector<double> out;
  for (const auto& item : value) {
    double v = 0;
    if (!item.IsScalar() || !YAML::convert<double>::decode(item, v) || !std::isfinite(v)) {
      fail(key, value, "expected a list of numbers");
    }
    if (v < min || v > max) {
      fail(key, value, "every number must be in [" + format_number(min) + ", " + format_number(max) + "]");
    }
    out.push_back(v);
  }
  return out;
}

std::vector<std::string> Config::keys() const {
  std::vector<std::string> out;
  for (const auto& entry : node_) out.push_back(entry.first.as<std::string>());
  return out;
}

void Config::expect_only(const std::vector<std::string>& allowed) const {
  for (const auto& key : keys()) {
    bool known = false;
    for (const auto& a : allowed) known = known || a == key;
    if (!known) {
      throw ConfigError(source_ + ": unknown key '" + path_of(key) + "' (allowed keys: " + join(allowed) + ")");
    }
  }
}

}  // namespace fsnav
