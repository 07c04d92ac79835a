#include "fsnav/sim/episodes.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fsnav/building/categories.hpp"
#include "fsnav/sim/generator.hpp"
#include "fsnav/sim/navigation.hpp"
#include "fsnav/sim/rng.hpp"

namespace fsnav::sim {

using nlohmann::json;

std::string to_json_line(const EpisodeRecord& e) {
  json j{{"format", kEpisodesFormat},  {"episode_id", e.episode_id}, {"building", e.building},
         {"goal_category", e.goal_category}, {"floor", e.floor}, {"start_m", {e.start_x, e.start_y}},
         {"start_yaw_rad", e.start_yaw}, {"geodesic_m", e.geodesic_m}, {"success_rule", e.success_rule}};
  if (e.cross_floor) j["cross_floor"] = *e.cross_floor;
  return j.dump();
}

bool goal_only_on_other_floors(const building::Building& building, const std::string& category, int floor) {
  bool anywhere = false;
  for (const building::ObjectBox& o : building.objects) {
    if (o.category != category) continue;
    if (o.floor == floor) return false;
    anywhere = true;
  }
  return anywhere;
}

Expected<EpisodeRecord, std::string> parse_episode_line(const std::string& line, const std::string& source, int line_number) {
  const std::string where = source + ":" + std::to_string(line_number);
  json j;
  try {
    j = json::parse(line);
  } catch (const json::parse_error& e) {
    return unexpected(where + ": not valid JSON: " + e.what());
  }
  if (!j.is_object()) return unexpected(where + ": an episode must be a JSON object");
  if (j.contains("format") && j["format"] != kEpisodesFormat)
    return unexpected(where + ": field 'format': expected \"" + std::string(kEpisodesFormat) + "\", got " + j["format"].dump());
  EpisodeRecord e;
  auto need = [&](const char* key, bool (json::*is)() const noexcept) -> const json* {
    if (!j.contains(key)) return nullptr;
    const json& v = j[key];
    return (v.*is)() ? &v : nullptr;
  };
  for (const auto& [key, is] : std::vector<std::pair<const char*, bool (json::*)() const noexcept>>{
           {"episode_id", &json::is_string}, {"building", &json::is_string}, {"goal_category", &json::is_string},
           {"floor", &json::is_number_integer}, {"start_m", &json::is_array}, {"start_yaw_rad", &json::is_number}}) {
    if (!need(key, is)) return unexpected(where + ": field '" + key + "': " + (j.contains(key) ? "wrong type" : "missing"));
  }
  const json& start = j["start_m"];
  if (start.size() != 2 || !start[0].is_number() || !start[1].is_number())
    return unexpected(where + ": field 'start_m': must be [x, y]");
  e.episode_id = j["episode_id"];
  e.building = j["building"];
  e.goal_category = j["goal_category"];
  if (!building::is_known_category(e.goal_category)) return unexpected(where + ": field 'goal_category': unknown category '" + e.goal_category + "'");
  e.floor = j["floor"];
  e.start_x = start[0], e.start_y = start[1];
  e.start_yaw = j["start_yaw_rad"];
  e.geodesic_m = j.value("geodesic_m", 0.0);
  if (j.contains("success_rule")) {
    const json& rule = j["success_rule"];
    if (!rule.is_string() || (rule != kRuleViewPoint && rule != kRuleFootprint))
      return unexpected(where + ": field 'success_rule': " + rule.dump() + ": allowed are \"" + kRuleViewPoint +
                        "\" and \"" + kRuleFootprint + "\"");
    e.success_rule = rule;
  }
  if (j.contains("cross_floor")) {
    if (!j["cross_floor"].is_boolean())
      return unexpected(where + ": field 'cross_floor': " + j["cross_floor"].dump() + ": allowed are true and false");
    e.cross_floor = j["cross_floor"].get<bool>();
  }
  return e;
}

Expected<std::vector<EpisodeRecord>, std::string> load_episodes(const std::string& path) {
  std::ifstream in(path);
  if (!in) return unexpected(path + ": cannot read");
  std::vector<EpisodeRecord> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    auto e = parse_episode_line(line, path, n);
    if (!e) return unexpected(e.error());
    out.push_back(*e);
  }
  return out;
}

namespace {
const char* bin_of(double d) { return d < 4.0 ? "easy <4 m" : d < 8.0 ? "medium 4-8 m" : "hard >=8 m"; }
}  // namespace

Difficulty difficulty_of(const std::vector<EpisodeRecord>& episodes, const std::map<std::string, int>& floors_of_building) {
  Difficulty d;
  std::vector<double> g;
  for (const auto& e : episodes) {
    ++d.by_bin[bin_of(e.geodesic_m)];
    ++d.by_category[e.goal_category];
    const auto f = floors_of_building.find(e.building);
    if (f != floors_of_building.end()) ++d.by_floor_count[f->second];
    if (e.cross_floor.value_or(false)) ++d.cross_floor;
    g.push_back(e.geodesic_m);
  }
  if (!g.empty()) {
    double sum = 0;
    for (double v : g) sum += v;
    d.mean_geodesic_m = sum / g.size();
    std::sort(g.begin(), g.end());
    d.median_geodesic_m = g[g.size() / 2];
  }
  return d;
}

std::string Difficulty::describe() const {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(2);
  s << "geodesic mean " << mean_geodesic_m << " m, median " << median_geodesic_m << " m; bins:";
  for (const auto& [bin, n] : by_bin) s << " " << bin << ": " << n << ";";
  s << " categories:";
  for (const auto& [c, n] : by_category) s << " " << c << " " << n;
  if (!by_floor_count.empty()) {
    s << "; episodes by building floors:";
    for (const auto& [f, n] : by_floor_count) s << " " << f << "F " << n;
  }
  const int episodes = [&] {
    int n = 0;
    for (const auto& [bin, k] : by_bin) n += k;
    return n;
  }();
  s << "; cross-floor (goal category only on other floors): " << cross_floor << " of " << episodes;
  if (episodes > 0) s << " (" << 100.0 * cross_floor / episodes << " %)";
  return s.str();
}

namespace {

// A goal category the sampler may ask for, with the floors that hold it and those that do not.
struct SamplerGoal {
  std::string category;
  GoalField field;
  std::vector<int> floors_with, floors_without;
};

std::vector<SamplerGoal> sampler_goals(const building::Building& building, const std::vector<std::string>& categories) {
  std::vector<SamplerGoal> goals;
  for (const auto& c : categories) {
    if (building.instances_of(c).empty()) continue;
    GoalField f = goal_field(building, c);
    if (f.view_points.empty()) continue;
    SamplerGoal goal{c, std::move(f), {}, {}};
    for (const building::Floor& floor : building.floors)
      (goal_only_on_other_floors(building, c, floor.index) ? goal.floors_without : goal.floors_with).push_back(floor.index);
    goals.push_back(std::move(goal));
  }
  return goals;
}

// Whether a cell of `floor` lies on a stair that floor has (navigable on both its floors, and
// neither's: a start there stands part way up, on no floor).
bool on_a_stair(const building::Building& building, const building::Floor& floor, const Cell& cell) {
  const auto centre = floor.grid.cell_center(cell);
  return std::any_of(building.stairs.begin(), building.stairs.end(), [&](const building::Stair& s) {
    return (s.lower_floor == floor.index || s.upper_floor == floor.index) && s.contains(centre.x(), centre.y());
  });
}

// Every navigable cell off the stairs, grouped by floor in the building's floor order.
class StartCells {
 public:
  explicit StartCells(const building::Building& building) {
    for (const auto& f : building.floors) {
      const size_t first = cells_.size();
      for (int r = 0; r < f.rows(); ++r)
        for (int c = 0; c < f.cols(); ++c)
          if (f.navigable.at(r, c) && !on_a_stair(building, f, {r, c})) cells_.push_back({f.index, {r, c}});
      ranges_.push_back({f.index, first, cells_.size()});
    }
  }
  bool empty() const { return cells_.empty(); }
  std::vector<int> all_floors() const {
    std::vector<int> floors;
    for (const auto& r : ranges_) floors.push_back(r.floor);
    return floors;
  }
  // Uniform over the cells of `floors` (one draw; over all floors it is cells_[below(size)]).
  std::optional<FloorCell> draw(const std::vector<int>& floors, Rng& rng) const {
    size_t total = 0;
    for (const auto& r : ranges_)
      if (std::find(floors.begin(), floors.end(), r.floor) != floors.end()) total += r.end - r.begin;
    if (total == 0) return std::nullopt;
    size_t k = rng.below(total);
    for (const auto& r : ranges_) {
      if (std::find(floors.begin(), floors.end(), r.floor) == floors.end()) continue;
      if (k < r.end - r.begin) return FloorCell{cells_[r.begin + k].first, cells_[r.begin + k].second};
      k -= r.end - r.begin;
    }
    return std::nullopt;
  }

 private:
  struct Range {
    int floor;
    size_t begin, end;
  };
  std::vector<std::pair<int, Cell>> cells_;
  std::vector<Range> ranges_;
};

int difficulty_bin(double geodesic_m) { return geodesic_m < 4.0 ? 0 : geodesic_m < 8.0 ? 1 : 2; }

// Rejection-samples a start on `floors` in the wanted bin; after enough tries any valid start
// (small buildings have no hard episodes).
std::optional<EpisodeRecord> sample_start(const building::Building& building, const SamplerGoal& goal, const StartCells& starts,
                                          const std::vector<int>& floors, int bin, int n, Rng& rng) {
  std::optional<EpisodeRecord> any_valid;
  for (int attempt = 0; attempt < 400; ++attempt) {
    const auto start = starts.draw(floors, rng);
    if (!start) break;
    const float d = goal.field.distance.at(start->floor, start->cell);
    if (!std::isfinite(d) || d < 1.0f) continue;
    const auto centre = building.floor(start->floor)->grid.cell_center(start->cell);
    EpisodeRecord e{building.name + ":" + std::to_string(n), building.name, goal.category, start->floor, centre.x(),
                    centre.y(), rng.uniform(-M_PI, M_PI), d};
    e.cross_floor = goal_only_on_other_floors(building, goal.category, start->floor);
    if (!any_valid) any_valid = e;
    if (difficulty_bin(d) == bin) return e;
  }
  return any_valid;
}

// Which of `count` episodes are cross-floor: `k` of them, by their own stream so that the
// choice does not shift the draws of the episodes themselves.
std::vector<bool> cross_floor_slots(int count, int k, uint64_t seed) {
  std::vector<int> order(static_cast<size_t>(count));
  for (int i = 0; i < count; ++i) order[static_cast<size_t>(i)] = i;
  Rng rng(seed ^ 0x63726f73732d666cull);  // "cross-fl"
  std::vector<bool> cross(static_cast<size_t>(count), false);
  for (int i = 0; i < std::min(k, count); ++i) {
    const size_t j = static_cast<size_t>(i) + rng.below(static_cast<uint64_t>(count - i));
    std::swap(order[static_cast<size_t>(i)], order[j]);
    cross[static_cast<size_t>(order[static_cast<size_t>(i)])] = true;
  }
  return cross;
}

std::vector<const SamplerGoal*> goals_for(const std::vector<SamplerGoal>& goals, bool cross_floor) {
  std::vector<const SamplerGoal*> out;
  for (const auto& g : goals)
    if (!(cross_floor ? g.floors_without : g.floors_with).empty()) out.push_back(&g);
  return out;
}

}  // namespace

std::vector<EpisodeRecord> sample_episodes(const building::Building& building, const std::vector<std::string>& categories, int count,
                                           uint64_t seed, int cross_floor_count) {
  Rng rng(seed);
  const std::vector<SamplerGoal> goals = sampler_goals(building, categories);
  std::vector<EpisodeRecord> out;
  if (goals.empty() || count <= 0) return out;
  const StartCells starts(building);
  if (starts.empty()) return out;
  const bool by_chance = cross_floor_count < 0;
  const std::vector<bool> cross = cross_floor_slots(count, by_chance ? 0 : cross_floor_count, seed);
  const std::vector<const SamplerGoal*> kinds[2] = {goals_for(goals, false), goals_for(goals, true)};
  const std::vector<int> every_floor = starts.all_floors();
  const double bin_share[3] = {0.3, 0.4, 0.3};
  for (int n = 0; n < count; ++n) {
    const double u = rng.uniform();
    const int bin = u < bin_share[0] ? 0 : u < bin_share[0] + bin_share[1] ? 1 : 2;
    // A slot for a kind the building cannot give (no category missing from a floor) takes
    // the other kind; the caller passes the shortfall on to the next building.
    // (Every goal has a floor with it, so a same-floor episode is always possible.)
    const bool want_cross = cross[static_cast<size_t>(n)] && !kinds[1].empty();
    const auto& candidates = kinds[want_cross ? 1 : 0];
    const SamplerGoal& goal = by_chance ? goals[rng.below(goals.size())] : *candidates[rng.below(candidates.size())];
    const std::vector<int>& floors = by_chance ? every_floor : want_cross ? goal.floors_without : goal.floors_with;
    if (auto e = sample_start(building, goal, starts, floors, bin, n, rng)) out.push_back(std::move(*e));
  }
  return out;
}

std::vector<EpisodeRecord> sample_semexp_episodes(const building::Building& building, const std::vector<std::string>& categories,
                                                  int count, uint64_t seed, double min_distance_m,
                                                  double success_distance_m) {
  Rng rng(seed);
  // Per category: the navigable cells a start may take (SemExp's possible_starting_locs).
  struct Goal {
    std::string category;
    std::vector<FloorCell> starts;
    DistanceField to_success;
  };
  std::vector<Goal> goals;
  for (const auto& category : categories) {
    if (building.instances_of(category).empty()) continue;
    // The sim runs an episode only when a goal instance can be seen (it has a view point).
    const GoalField seen = goal_field(building, category, success_distance_m);
    if (seen.instances_with_view_points.empty()) continue;
    Goal goal{category, {}, geodesic_field(building, footprint_region(building, category, success_distance_m))};
    for (const building::Floor& f : building.floors)
      for (int r = 0; r < f.rows(); ++r)
        for (int c = 0; c < f.cols(); ++c) {
          if (!f.navigable.at(r, c)) continue;
          const float d = goal.to_success.at(f.index, {r, c});
          if (std::isfinite(d) && d >= min_distance_m && std::isfinite(seen.distance.at(f.index, {r, c})))
            goal.starts.push_back({f.index, {r, c}});
        }
    if (!goal.starts.empty()) goals.push_back(std::move(goal));
  }
  std::vector<EpisodeRecord> out;
  if (goals.empty()) return out;
  for (int n = 0; n < count; ++n) {
    const Goal& goal = goals[rng.below(goals.size())];
    const FloorCell& start = goal.starts[rng.below(goal.starts.size())];
    const auto centre = building.floor(start.floor)->grid.cell_center(start.cell);
    EpisodeRecord e{building.name + ":" + std::to_string(n), building.name, goal.category, start.floor, centre.x(),
                    centre.y(), rng.uniform(-M_PI, M_PI), goal.to_success.at(start.floor, start.cell), kRuleFootprint};
    e.cross_floor = goal_only_on_other_floors(building, goal.category, start.floor);
    out.push_back(std::move(e));
  }
  return out;
}

namespace {

// Bump when the generator or sampler changes what a set contains. 2: every line declares
// its success_rule (the episodes are otherwise those of version 1). 3: a configured share of
// the episodes is cross-floor (`cross_floor_share`, config/sets.yaml) and every line says
// whether it is (`cross_floor`); buildings are those of version 2. 4: no start on a stair's
// footprint (3.6 % of version 3's hm3d-like starts stood part way up a ramp, labelled with a
// floor they were not on); buildings are those of version 2.
constexpr int kSetVersion = 4;

struct SetRecipe {
  std::string name;
  int buildings;
  int episodes;
  const std::vector<std::string>* categories;
  double width_min, width_max, depth_min, depth_max;
  double floor_share[3];  // share of 1, 2, 3-floor buildings
  uint64_t seed;
  // Default share of episodes whose goal category is only on other floors than the start.
  // ESTIMATES, not measured figures (docs/sim.md, "Cross-floor episodes"): no published
  // per-episode count was found. ASCENT (Gong et al. 2025, arXiv 2505.23019v2, abstract):
  // "most episodes in widely used benchmarks such as HM3D and MP3D involve multi-floor
  // buildings, with many requiring explicit floor transitions". Read as 0.4 of the episodes
  // in multi-floor buildings (55 % of hm3d-like's, 82 % of mp3d-like's): 0.2 and 0.3.
  double cross_floor_share;
};

const SetRecipe* recipe(const std::string& name) {
  static const std::vector<SetRecipe> recipes{
      {"hm3d-like", 20, 2000, &building::hm3d_categories(), 14, 20, 10, 14, {0.6, 0.3, 0.1}, 0x484d3344ull, 0.2},
      {"mp3d-like", 11, 2195, &building::mp3d_categories(), 20, 28, 13, 18, {0.3, 0.4, 0.3}, 0x4d503344ull, 0.3},
  };
  for (const auto& r : recipes)
    if (r.name == name) return &r;
  return nullptr;
}

// One building of a set and the seed of its episodes, drawn before anything is generated
// (in the order the generator has always drawn them, so the buildings stay those of before).
struct BuildingPlan {
  GeneratorParams params;
  int episodes = 0;
  uint64_t sample_seed = 0;
};

std::vector<BuildingPlan> plan_buildings(const SetRecipe& r) {
  Rng rng(r.seed);
  std::vector<BuildingPlan> plans;
  for (int i = 0; i < r.buildings; ++i) {
    BuildingPlan p;
    p.params.name = r.name.substr(0, 4) + "-b" + (i < 10 ? "0" : "") + std::to_string(i);
    p.params.seed = rng.next();
    const double u = rng.uniform();
    p.params.floors = u < r.floor_share[0] ? 1 : u < r.floor_share[0] + r.floor_share[1] ? 2 : 3;
    p.params.width_m = std::round(rng.uniform(r.width_min, r.width_max));
    p.params.depth_m = std::round(rng.uniform(r.depth_min, r.depth_max));
    p.episodes = r.episodes / r.buildings + (i < r.episodes % r.buildings ? 1 : 0);
    p.sample_seed = rng.next();
    plans.push_back(p);
  }
  return plans;
}

int multi_floor_episodes(const std::vector<BuildingPlan>& plans) {
  int n = 0;
  for (const auto& p : plans) n += p.params.floors > 1 ? p.episodes : 0;
  return n;
}

std::string share_text(double share) {
  std::ostringstream s;
  s << share;
  return s.str();
}

// Only buildings of several floors can give cross-floor episodes.
std::optional<std::string> refuse_options(const std::string& name, const std::vector<BuildingPlan>& plans,
                                          const SetOptions& options) {
  int total = 0;
  for (const auto& p : plans) total += p.episodes;
  const int multi = multi_floor_episodes(plans);
  const double max_share = static_cast<double>(multi) / total;
  const double share = options.cross_floor_share;
  if (std::isfinite(share) && share >= 0 && share <= max_share + 1e-12) return std::nullopt;
  return options.source + ": key '" + name + ".cross_floor_share' = '" + share_text(share) + "': allowed range is [0, " +
         share_text(std::floor(max_share * 1e4) / 1e4) + "] (" + std::to_string(multi) + " of the set's " +
         std::to_string(total) + " episodes are in buildings of more than one floor)";
}

// A cached copy is reused only when it is of this version and was made with these options.
std::optional<SetInfo> cached_set(const std::string& name, const SetInfo& where, const SetOptions& options) {
  std::ifstream manifest(where.directory + "/set.json");
  json m;
  if (!manifest || !(manifest >> m) || m.value("version", 0) != kSetVersion || m.value("set", "") != name) return std::nullopt;
  if (!m.contains("cross_floor_share") || !m["cross_floor_share"].is_number() ||
      m["cross_floor_share"].get<double>() != options.cross_floor_share)
    return std::nullopt;
  auto episodes = load_episodes(where.episodes_path);
  if (!episodes) return std::nullopt;
  SetInfo info = where;
  std::map<std::string, int> floors_of;
  for (const auto& b : m["buildings"]) {
    info.building_paths.push_back(info.directory + "/" + b["file"].get<std::string>());
    floors_of[b["name"]] = b["floors"];
  }
  info.episode_count = static_cast<int>(episodes->size());
  info.difficulty = difficulty_of(*episodes, floors_of);
  info.from_cache = true;
  return info;
}

}  // namespace

const std::vector<std::string>& builtin_set_names() {
  static const std::vector<std::string> names{"hm3d-like", "mp3d-like"};
  return names;
}

std::optional<SetOptions> default_set_options(const std::string& name) {
  const SetRecipe* r = recipe(name);
  if (!r) return std::nullopt;
  SetOptions o;
  o.cross_floor_share = r->cross_floor_share;
  return o;
}

SetOptions load_set_options(const Config& config, const std::string& name) {
  config.expect_only(builtin_set_names());
  SetOptions o = default_set_options(name).value_or(SetOptions{});
  o.source = config.source();
  if (!config.has(name)) return o;
  const Config section = config.section(name);
  section.expect_only({"cross_floor_share"});
  o.cross_floor_share = section.get_double("cross_floor_share", 0.0, 1.0, o.cross_floor_share);
  return o;
}

Expected<SetInfo, std::string> make_builtin_set(const std::string& name, const std::string& cache_dir) {
  const auto defaults = default_set_options(name);
  if (!defaults) return unexpected("unknown set '" + name + "': allowed are hm3d-like, mp3d-like");
  return make_builtin_set(name, cache_dir, *defaults);
}

Expected<SetInfo, std::string> make_builtin_set(const std::string& name, const std::string& cache_dir,
                                                const SetOptions& options) {
  const SetRecipe* r = recipe(name);
  if (!r) return unexpected("unknown set '" + name + "': allowed are hm3d-like, mp3d-like");
  const std::vector<BuildingPlan> plans = plan_buildings(*r);
  if (auto refused = refuse_options(name, plans, options)) return unexpected(*refused);
  SetInfo info;
  info.name = name;
  info.directory = (std::filesystem::path(cache_dir) / name).string();
  info.episodes_path = info.directory + "/episodes.jsonl";
  if (auto cached = cached_set(name, info, options)) return *cached;
  std::map<std::string, int> floors_of;
  std::vector<EpisodeRecord> all;
  json manifest_buildings = json::array();
  // The cross-floor quota goes to the buildings of several floors in proportion to their
  // episodes; what one cannot give passes to the next.
  int total = 0;
  for (const auto& p : plans) total += p.episodes;
  int quota_left = static_cast<int>(std::lround(options.cross_floor_share * total));
  int multi_left = multi_floor_episodes(plans);
  for (const BuildingPlan& plan : plans) {
    const building::Building b = generate_building(plan.params);
    auto path = building::write_building(b, info.directory);
    if (!path) return unexpected(path.error());
    info.building_paths.push_back(*path);
    floors_of[b.name] = plan.params.floors;
    manifest_buildings.push_back({{"name", b.name}, {"file", b.name + ".json"}, {"floors", plan.params.floors}});
    int cross = 0;
    if (plan.params.floors > 1) {
      cross = std::min(plan.episodes,
                       static_cast<int>(std::lround(static_cast<double>(quota_left) * plan.episodes / multi_left)));
      multi_left -= plan.episodes;
    }
    auto episodes = sample_episodes(b, *r->categories, plan.episodes, plan.sample_seed, cross);
    for (const auto& e : episodes) quota_left -= e.cross_floor.value_or(false) ? 1 : 0;
    all.insert(all.end(), episodes.begin(), episodes.end());
  }
  std::ofstream out(info.episodes_path);
  for (const auto& e : all) out << to_json_line(e) << "\n";
  out.close();
  if (!out) return unexpected("cannot write '" + info.episodes_path + "'");
  const std::string manifest_path = info.directory + "/set.json";
  std::ofstream manifest(manifest_path);
  manifest << json{{"set", name},
                   {"version", kSetVersion},
                   {"cross_floor_share", options.cross_floor_share},
                   {"buildings", manifest_buildings},
                   {"episodes", all.size()}}
                  .dump(1);
  if (!manifest) return unexpected("cannot write '" + manifest_path + "'");
  info.episode_count = static_cast<int>(all.size());
  info.difficulty = difficulty_of(all, floors_of);
  return info;
}

}  // namespace fsnav::sim
