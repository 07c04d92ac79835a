#pragma once
// YAML configuration with typed, validated access. Every error names the file, the key,
// the value and what is allowed, so a wrong setting stops a process with a clear message.
#include <yaml-cpp/yaml.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace fsnav {

class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Config {
 public:
  // Throws ConfigError when the file is missing or is not valid YAML.
  static Config load(const std::string& path);
  static Config parse(const std::string& text, const std::string& source_name);

  // A nested mapping; keys of the result are reported with their full dotted path.
  Config section(const std::string& key) const;
  bool has(const std::string& key) const;

  std::string get_string(const std::string& key) const;
  std::string get_string(const std::string& key, const std::string& fallback) const;
  std::string get_one_of(const std::string& key, const std::vector<std::string>& allowed) const;
  std::string get_one_of(const std::string& key, const std::vector<std::string>& allowed,
                         const std::string& fallback) const;
  bool get_bool(const std::string& key) const;
  bool get_bool(const std::string& key, bool fallback) const;
  long long get_int(const std::string& key, long long min, long long max) const;
  long long get_int(const std::string& key, long long min, long long max, long long fallback) const;
  // get_int for an `int` field; the range keeps the value within int.
  int get_int32(const std::string& key, int min, int max) const;
  double get_double(const std::string& key, double min, double max) const;
  double get_double(const std::string& key, double min, double max, double fallback) const;
  std::vector<std::string> get_string_list(const std::string& key) const;
  std::vector<double> get_double_list(const std::string& key, double min, double max) const;
  // Keys of a mapping, in file order.
  std::vector<std::string> keys() const;
  // Stops on a key that is not in `allowed` (catches typos such as "budjet").
  void expect_only(const std::vector<std::string>& allowed) const;

  const std::string& source() const { return source_; }
  const std::string& prefix() const { return prefix_; }

 private:
  Config(YAML::Node node, std::string source, std::string prefix);
  YAML::Node find(const std::string& key) const;
  YAML::Node require(const std::string& key, const std::string& expected) const;
  std::string path_of(const std::string& key) const;
  [[noreturn]] void fail(const std::string& key, const YAML::Node& value, const std::string& allowed) const;

  YAML::Node node_;
  std::string source_;
  std::string prefix_;
};

}  // namespace fsnav
