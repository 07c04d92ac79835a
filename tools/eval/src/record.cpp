#include "fsnav/eval/record.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "fsnav/common/fallback_causes.hpp"
#include "fsnav/json_fields/json_fields.hpp"

namespace fsnav::eval {

using nlohmann::json;

namespace {

constexpr std::array<const char*, 6> kFailureNames{"none",        "false_positive", "false_negative",
                                                   "no_frontier", "step_out",       "near_miss"};

using json_fields::Field;

// The text of an optional field; empty when absent.
std::string optional_text(const Field& in, const std::string& key) { return in.has(key) ? in[key].text() : ""; }

json counters_to_json(const RecordCounters& c) {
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
  if (c.recalled_views > 0) {
    out["recalled_views"] = c.recalled_views;
    out["recalled_views_in_sight"] = c.recalled_views_in_sight;
  }
  return out;
}

// {"cause": count, ...}: known causes, positive counts, summing to `fallbacks`.
std::map<std::string, long> read_fallback_causes(const Field& field, long fallbacks) {
  if (!field.value().is_object()) field.fail_got("must be an object of cause: count");
  std::map<std::string, long> causes;
  long sum = 0;
  for (const auto& [name, count] : field.value().items()) {
    const auto cause = msg::fallback_cause_from_name(name);
    if (!cause || *cause == fsnav_msg_FALLBACK_NONE) field.fail("names an unknown cause \"" + name + "\"");
    if (!count.is_number_integer() || count.get<long long>() <= 0)
      field.fail("must count \"" + name + "\" with a positive integer, got " + count.dump());
    causes[name] = count.get<long>();
    sum += causes[name];
  }
  if (sum != fallbacks) field.fail("sums to " + std::to_string(sum) + " but fallbacks is " + std::to_string(fallbacks));
  return causes;
}

RecordCounters read_counters(const Field& in) {
  RecordCounters c;
  c.calls = in["calls"].count();
  c.image_calls = in["image_calls"].count();
  c.think_s = in["think_s"].number(0, 1e9);
  c.gate_calls = in["gate_calls"].count();
  c.gate_vetoes = in["gate_vetoes"].count();
  c.gate_fail_open = in["gate_fail_open"].count();
  c.floor_calls = in["floor_calls"].count();
  c.rescans_fired = in["rescans_fired"].count();
  c.rescans_yielding = in["rescans_yielding"].count();
  c.triggers = in["triggers"].count();
  c.fallbacks = in["fallbacks"].count();
  if (const auto causes = in.optional("fallback_causes")) c.fallback_causes = read_fallback_causes(*causes, c.fallbacks);
  if (in.has("recalled_views")) {
    c.recalled_views = in["recalled_views"].count();
    c.recalled_views_in_sight = in["recalled_views_in_sight"].count();
    if (c.recalled_views_in_sight > c.recalled_views)
      in["recalled_views_in_sight"].fail("exceeds recalled_views (" + std::to_string(c.recalled_views) + ")");
  }
  if (c.image_calls > c.calls) in["image_calls"].fail("exceeds calls (" + std::to_string(c.calls) + ")");
  if (c.gate_vetoes > c.gate_calls) in["gate_vetoes"].fail("exceeds gate_calls (" + std::to_string(c.gate_calls) + ")");
  if (c.rescans_yielding > c.rescans_fired)
    in["rescans_yielding"].fail("exceeds rescans_fired (" + std::to_string(c.rescans_fired) + ")");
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
std::optional<EndState> read_end_state(const Field& in, bool success) {
  static const std::array<const char*, 4> kKeys{"dts_m", "end_pose", "end_floor", "goal_distance_m"};
  if (std::none_of(kKeys.begin(), kKeys.end(), [&](const char* key) { return in.has(key); })) return std::nullopt;
  EndState end;
  end.dts_m = in["dts_m"].number(0, 1e9);
  if (success && end.dts_m != 0) in["dts_m"].fail_got("must be 0 for a successful episode");
  const auto pose = in["end_pose"].numbers(3, "[x, y, yaw]");
  std::copy(pose.begin(), pose.end(), end.pose.begin());
  const long floor = in["end_floor"].count();
  if (floor > 1000) in["end_floor"].fail_got("must be a floor index below 1000");
  end.floor = static_cast<int>(floor);
  const Field goal_distance = in["goal_distance_m"];
  end.goal_distance_m = goal_distance.is_null() ? std::numeric_limits<double>::infinity() : goal_distance.number(0, 1e9);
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

namespace {

EpisodeRecord read_record(const std::string& line, const std::string& where) {
  const nlohmann::json object = json_fields::parse_object(line, where, "a results line");
  const Field in(object, where);
  EpisodeRecord r;
  r.episode_id = in["episode_id"].text();
  r.arm = in["arm"].text();
  if (r.episode_id.empty()) in["episode_id"].fail("is empty");
  if (r.arm.empty()) in["arm"].fail("is empty");
  r.benchmark = optional_text(in, "benchmark");
  r.building = optional_text(in, "building");
  r.goal = optional_text(in, "goal");
  if (const auto seed = in.optional("seed")) r.seed = seed->unsigned_integer();
  if (const auto wall = in.optional("wall_s")) r.wall_s = wall->number(0, 1e9);
  if (const auto rule = in.optional("success_rule")) r.success_rule = rule->one_of({kRuleViewPoint, kRuleFootprint});
  if (const auto cross = in.optional("cross_floor")) r.cross_floor = cross->boolean();
  if (const auto error = in.optional("error")) {
    r.error = error->text();
    if (r.error.empty()) error->fail("is empty (leave it out for a finished episode)");
    return r;
  }
  r.success = in["success"].boolean();
  r.spl = in["spl"].number(0, 1);
  r.steps = in["steps"].count();
  r.path_length_m = in["path_length_m"].number(0, 1e9);
  r.geodesic_m = in["geodesic_m"].number(0, 1e9);
  const Field failure = in["failure_class"];
  r.failure = *failure_from_string(failure.one_of({kFailureNames.begin(), kFailureNames.end()}));
  if (r.success != (r.failure == FailureClass::None))
    failure.fail(std::string("is \"") + to_string(r.failure) + "\" but success is " + (r.success ? "true" : "false"));
  if (!r.success && r.spl > 0) in["spl"].fail("must be 0 for a failed episode");
  r.counters = read_counters(in);
  r.end = read_end_state(in, r.success);
  return r;
}

}  // namespace

EpisodeRecord parse_record(const std::string& line, const std::string& where) {
  try {
    return read_record(line, where);
  } catch (const json_fields::FieldError& e) {
    throw RecordError(e.what());
  }
}

}  // namespace fsnav::eval
