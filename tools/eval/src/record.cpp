#include "fsnav/eval/record.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "fsnav/common/fallback_causes.hpp"

namespace fsnav::eval {

using nlohmann::json;

namespace {

constexpr std::array<const char*, 6> kFailureNames{"none",        "false_positive", "false_negative",
                                                   "no_frontier", "step_out",       "near_miss"};

// Reads one field with its type checked; the error names the line and the field.
class FieldReader {
 public:
  FieldReader(const json& object, const std::string& where) : object_(object), where_(where) {}

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw RecordError(where_ + ": field '" + key + "' " + problem);
  }

  bool has(const std::string& key) const { return object_.contains(key); }

  const json& require(const std::string& key) const {
    const auto it = object_.find(key);
    if (it == object_.end()) fail(key, "is missing");
    return *it;
  }

  std::string text(const std::string& key) const {
    const json& value = require(key);
    if (!value.is_string()) fail(key, "must be a string, got " + value.dump());
    return value.get<std::string>();
  }

  std::string text_or_empty(const std::string& key) const { return object_.contains(key) ? text(key) : ""; }

  bool boolean(const std::string& key) const {
    const json& value = require(key);
    if (!value.is_boolean()) fail(key, "must be true or false, got " + value.dump());
    return value.get<bool>();
  }

  double number(const std::string& key, double min, double max) const {
    const json& value = require(key);
    if (!value.is_number()) fail(key, "must be a number, got " + value.dump());
    const double x = value.get<double>();
    if (!(x >= min && x <= max))
      fail(key, "must lie in [" + json(min).dump() + ", " + json(max).dump() + "], got " + value.dump());
    return x;
  }

  const json& array_of_numbers(const std::string& key, size_t size, const std::string& shape) const {
    const json& value = require(key);
    bool ok = value.is_array() && value.size() == size;
    for (size_t i = 0; ok && i < size; ++i) ok = value[i].is_number() && std::isfinite(value[i].get<double>());
    if (!ok) fail(key, "must be " + shape + " (" + std::to_string(size) + " finite numbers), got " + value.dump());
    return value;
  }

  long count(const std::string& key) const {
    const json& value = require(key);
    if (!value.is_number_integer() || value.get<long long>() < 0)
      fail(key, "must be a non-negative integer, got " + value.dump());
    return value.get<long>();
  }

  unsigned long long seed(const std::string& key) const {
    if (!object_.contains(key)) return 0;
    const json& value = object_.at(key);
    if (!value.is_number_unsigned() && !(value.is_number_integer() && value.get<long long>() >= 0))
      fail(key, "must be a non-negative integer, got " + value.dump());
    return value.get<unsigned long long>();
  }

 private:
  const json& object_;
  const std::string& where_;
};

json counters_to_json(const Counters& c) {
  json out{{"calls", c.calls},
              {"image_calls", c.image_calls},
              {"think_s", c.think_s},
              {"gate_calls", c.gate_calls},
              {"gate_vetoes", c.gate_vetoes},
              {"gate_fail_open", c.gate_fail_open},
              {"floor_calls", c.floor_calls},
              {"rescans_fired", c.rescans_fired},
              {"rescans_yielding", c.rescans_yielding},
              {"triggers", c.triggers},
              {"fallbacks", c.fallbacks}};
  if (!c.fallback_causes.empty()) out["fallback_causes"] = c.fallback_causes;
  return out;
}

// {"cause": count, ...}: known causes, positive counts, summing to `fallbacks`.
std::map<std::string, long> read_fallback_causes(const FieldReader& in, long fallbacks) {
  const json& value = in.require("fallback_causes");
  if (!value.is_object()) in.fail("fallback_causes", "must be an object of cause: count, got " + value.dump());
  std::map<std::string, long> causes;
  long sum = 0;
  for (const auto& [name, count] : value.items()) {
    const auto cause = msg::fallback_cause_from_name(name);
    if (!cause || *cause == fsnav_msg_FALLBACK_NONE)
      in.fail("fallback_causes", "names an unknown cause \"" + name + "\"");
    if (!count.is_number_integer() || count.get<long long>() <= 0)
      in.fail("fallback_causes", "must count \"" + name + "\" with a positive integer, got " + count.dump());
    causes[name] = count.get<long>();
    sum += causes[name];
  }
  if (sum != fallbacks)
    in.fail("fallback_causes", "sums to " + std::to_string(sum) + " but fallbacks is " + std::to_string(fallbacks));
  return causes;
}

Counters read_counters(const FieldReader& in) {
  Counters c;
  c.calls = in.count("calls");
  c.image_calls = in.count("image_calls");
  c.think_s = in.number("think_s", 0, 1e9);
  c.gate_calls = in.count("gate_calls");
  c.gate_vetoes = in.count("gate_vetoes");
  c.gate_fail_open = in.count("gate_fail_open");
  c.floor_calls = in.count("floor_calls");
  c.rescans_fired = in.count("rescans_fired");
  c.rescans_yielding = in.count("rescans_yielding");
  c.triggers = in.count("triggers");
  c.fallbacks = in.count("fallbacks");
  if (in.has("fallback_causes")) c.fallback_causes = read_fallback_causes(in, c.fallbacks);
  if (c.image_calls > c.calls) in.fail("image_calls", "exceeds calls (" + std::to_string(c.calls) + ")");
  if (c.gate_vetoes > c.gate_calls) in.fail("gate_vetoes", "exceeds gate_calls (" + std::to_string(c.gate_calls) + ")");
  if (c.rescans_yielding > c.rescans_fired)
    in.fail("rescans_yielding", "exceeds rescans_fired (" + std::to_string(c.rescans_fired) + ")");
  return c;
}

json end_state_to_json(const EndState& end) {
  // A floor without a goal box has no distance to one: null.
  const json goal_distance = std::isfinite(end.goal_distance_m) ? json(end.goal_distance_m) : json(nullptr);
  return json{{"dts_m", end.dts_m},
              {"end_pose", {end.pose[0], end.pose[1], end.pose[2]}},
              {"end_floor", end.floor},
              {"goal_distance_m", goal_distance}};
}

// The end state is recorded whole or not at all (files written before it was recorded).
std::optional<EndState> read_end_state(const FieldReader& in, bool success) {
  static const std::array<const char*, 4> kKeys{"dts_m", "end_pose", "end_floor", "goal_distance_m"};
  if (std::none_of(kKeys.begin(), kKeys.end(), [&](const char* key) { return in.has(key); })) return std::nullopt;
  EndState end;
  end.dts_m = in.number("dts_m", 0, 1e9);
  if (success && end.dts_m != 0) in.fail("dts_m", "must be 0 for a successful episode, got " + json(end.dts_m).dump());
  const json& pose = in.array_of_numbers("end_pose", 3, "[x, y, yaw]");
  for (size_t i = 0; i < 3; ++i) end.pose[i] = pose[i].get<double>();
  const long floor = in.count("end_floor");
  if (floor > 1000) in.fail("end_floor", "must be a floor index below 1000, got " + std::to_string(floor));
  end.floor = static_cast<int>(floor);
  const json& goal_distance = in.require("goal_distance_m");
  end.goal_distance_m =
      goal_distance.is_null() ? std::numeric_limits<double>::infinity() : in.number("goal_distance_m", 0, 1e9);
  return end;
}

}  // namespace

const char* to_string(FailureClass failure) { return kFailureNames[static_cast<size_t>(failure)]; }

size_t failure_index(FailureClass failure) {
  const auto it = std::find(kFailureClasses.begin(), kFailureClasses.end(), failure);
  if (it == kFailureClasses.end()) throw std::logic_error("failure_index: success has no failure class");
  return static_cast<size_t>(it - kFailureClasses.begin());
}

std::optional<FailureClass> failure_from_string(const std::string& text) {
  for (size_t i = 0; i < kFailureNames.size(); ++i)
    if (text == kFailureNames[i]) return static_cast<FailureClass>(i);
  return std::nullopt;
}

std::string to_json_line(const EpisodeRecord& r) {
  json line{{"episode_id", r.episode_id}, {"arm", r.arm},   {"benchmark", r.benchmark}, {"building", r.building},
            {"goal", r.goal},             {"seed", r.seed}, {"wall_s", r.wall_s}};
  if (!r.success_rule.empty()) line["success_rule"] = r.success_rule;
  if (r.cross_floor) line["cross_floor"] = *r.cross_floor;
  if (!r.ok()) {
    line["error"] = r.error;
    return line.dump();
  }
  line["success"] = r.success;
  line["spl"] = r.spl;
  line["steps"] = r.steps;
  line["path_length_m"] = r.path_length_m;
  line["geodesic_m"] = r.geodesic_m;
  line["failure_class"] = to_string(r.failure);
  line.update(counters_to_json(r.counters));
  if (r.end) line.update(end_state_to_json(*r.end));
  return line.dump();
}

EpisodeRecord parse_record(const std::string& line, const std::string& where) {
  json object;
  try {
    object = json::parse(line);
  } catch (const json::parse_error& e) {
    throw RecordError(where + ": not valid JSON (" + e.what() + ")");
  }
  if (!object.is_object()) throw RecordError(where + ": a results line must be a JSON object");
  const FieldReader in(object, where);
  EpisodeRecord r;
  r.episode_id = in.text("episode_id");
  r.arm = in.text("arm");
  if (r.episode_id.empty()) in.fail("episode_id", "is empty");
  if (r.arm.empty()) in.fail("arm", "is empty");
  r.benchmark = in.text_or_empty("benchmark");
  r.building = in.text_or_empty("building");
  r.goal = in.text_or_empty("goal");
  r.seed = in.seed("seed");
  r.wall_s = object.contains("wall_s") ? in.number("wall_s", 0, 1e9) : 0;
  r.success_rule = in.text_or_empty("success_rule");
  if (in.has("success_rule") && !is_success_rule(r.success_rule))
    in.fail("success_rule", std::string("must be \"") + kRuleViewPoint + "\" or \"" + kRuleFootprint + "\", got \"" +
                                r.success_rule + "\"");
  if (in.has("cross_floor")) r.cross_floor = in.boolean("cross_floor");
  if (object.contains("error")) {
    r.error = in.text("error");
    if (r.error.empty()) in.fail("error", "is empty (leave it out for a finished episode)");
    return r;
  }
  r.success = in.boolean("success");
  r.spl = in.number("spl", 0, 1);
  r.steps = in.count("steps");
  r.path_length_m = in.number("path_length_m", 0, 1e9);
  r.geodesic_m = in.number("geodesic_m", 0, 1e9);
  const std::string failure = in.text("failure_class");
  const auto parsed = failure_from_string(failure);
  if (!parsed)
    in.fail("failure_class",
            "must be one of none, false_positive, false_negative, no_frontier, step_out, near_miss, got \"" +
                failure + "\"");
  r.failure = *parsed;
  if (r.success != (r.failure == FailureClass::None))
    in.fail("failure_class", std::string("is \"") + failure + "\" but success is " + (r.success ? "true" : "false"));
  if (!r.success && r.spl > 0) in.fail("spl", "must be 0 for a failed episode");
  r.counters = read_counters(in);
  r.end = read_end_state(in, r.success);
  return r;
}

}  // namespace fsnav::eval
