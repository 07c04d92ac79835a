#include "fsnav/episodes/episodes.hpp"

#include <climits>
#include <fstream>
#include <set>

#include "fsnav/building/categories.hpp"

namespace fsnav::episodes {

using json_fields::Field;
using json_fields::FieldError;
using nlohmann::json;

bool is_success_rule(const std::string& text) { return text == kRuleViewPoint || text == kRuleFootprint; }

std::string to_json_line(const Episode& e) {
  json j{{"format", kEpisodesFormat},  {"episode_id", e.episode_id}, {"building", e.building},
         {"goal_category", e.goal_category}, {"floor", e.floor}, {"start_m", {e.start_x, e.start_y}},
         {"start_yaw_rad", e.start_yaw}, {"geodesic_m", e.geodesic_m}, {"success_rule", e.success_rule}};
  if (e.cross_floor) j["cross_floor"] = *e.cross_floor;
  return j.dump();
}

Episode parse_episode_line(const std::string& line, const std::string& where) {
  const json object = json_fields::parse_object(line, where, "an episode");
  const Field f(object, where);
  if (const auto format = f.optional("format")) format->one_of({kEpisodesFormat});
  Episode e;
  e.episode_id = f["episode_id"].non_empty_text();
  e.building = f["building"].non_empty_text();
  e.goal_category = f["goal_category"].non_empty_text();
  if (!building::is_known_category(e.goal_category)) f["goal_category"].fail_got("must be a known category");
  e.floor = static_cast<int>(f["floor"].integer(0, INT_MAX));
  const auto start = f["start_m"].numbers(2, "[x, y] in metres");
  e.start_x = start[0], e.start_y = start[1];
  e.start_yaw = f["start_yaw_rad"].number();
  if (const auto geodesic = f.optional("geodesic_m")) e.geodesic_m = geodesic->number();
  if (const auto rule = f.optional("success_rule")) e.success_rule = rule->one_of({kRuleViewPoint, kRuleFootprint});
  if (const auto cross = f.optional("cross_floor")) e.cross_floor = cross->boolean();
  return e;
}

void for_each_episode(const std::string& path, const std::function<void(Episode, const std::string& where)>& each) {
  std::ifstream in(path);
  if (!in) throw FieldError(path + ": cannot be read");
  std::set<std::string> ids;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const std::string where = path + ":" + std::to_string(number);
    Episode e = parse_episode_line(line, where);
    if (!ids.insert(e.episode_id).second) throw FieldError(where + ": field 'episode_id' repeats \"" + e.episode_id + "\"");
    each(std::move(e), where);
  }
}

std::vector<Episode> read_episodes(const std::string& path) {
  std::vector<Episode> out;
  for_each_episode(path, [&](Episode e, const std::string&) { out.push_back(std::move(e)); });
  return out;
}

}  // namespace fsnav::episodes
