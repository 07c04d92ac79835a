#pragma once
// Episode files in the `fsnav-episodes/1` format (DESIGN.md §5, docs/sim.md): JSON Lines,
// one episode per line, blank lines ignored. Every malformed line is refused with a
// json_fields::FieldError naming "<file>:<line>" and the field.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fsnav/json_fields/json_fields.hpp"

namespace fsnav::episodes {

inline constexpr const char* kEpisodesFormat = "fsnav-episodes/1";

// How an episode is scored, declared by every line (`success_rule`):
//   habitat_view_point  habitat's ObjectNav rule (HM3D, MP3D): STOP within 0.1 m, along
//                       navigable space, of a view point of a goal instance;
//   semexp_footprint    SemExp's Gibson rule: STOP within 1.0 m of a goal footprint.
// A line without the field is habitat_view_point: the rule every file was scored by before
// the field existed.
inline constexpr const char* kRuleViewPoint = "habitat_view_point";
inline constexpr const char* kRuleFootprint = "semexp_footprint";
bool is_success_rule(const std::string& text);

// One line of an episode file.
struct Episode {
  std::string episode_id;     // non-empty, unique within its file
  std::string building;       // the building's name
  std::string goal_category;  // a known category (fsnav/building/categories.hpp)
  int floor = 0;              // the start's floor index, >= 0
  double start_x = 0, start_y = 0, start_yaw = 0;
  double geodesic_m = 0;  // shortest path to the success region (optional; 0 when absent)
  std::string success_rule = kRuleViewPoint;
  // The goal category exists only on other floors than the start (field `cross_floor`; the
  // benchmark's cross-floor split). Empty for a line written before the field.
  std::optional<bool> cross_floor;
};

std::string to_json_line(const Episode& e);  // no trailing newline

// Parses one line; `where` names it ("<file>:<line>"). Throws json_fields::FieldError.
Episode parse_episode_line(const std::string& line, const std::string& where);

// Calls `each` with every episode of the file, in file order, and where it stands
// ("<file>:<line>"), so a reader's own rules name the line too. Throws
// json_fields::FieldError for an unreadable file, a malformed line or an id that repeats.
void for_each_episode(const std::string& path, const std::function<void(Episode, const std::string& where)>& each);
std::vector<Episode> read_episodes(const std::string& path);

}  // namespace fsnav::episodes
