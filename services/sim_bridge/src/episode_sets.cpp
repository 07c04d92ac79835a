// The built-in benchmark sets, generated on demand into a cache folder, and the difficulty
// statistics of an episode list.
#include "fsnav/sim_bridge/episode_sets.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "fsnav/building/categories.hpp"
#include "fsnav/json_fields/json_fields.hpp"
#include "fsnav/sim_bridge/episode_sampler.hpp"
#include "fsnav/sim_bridge/generator.hpp"
#include "fsnav/sim_bridge/rng.hpp"

namespace fsnav::sim_bridge {

using nlohmann::json;

namespace {
const char* bin_of(double d) { return d < 4.0 ? "easy <4 m" : d < 8.0 ? "medium 4-8 m" : "hard >=8 m"; }
}  // namespace

Difficulty difficulty_of(const std::vector<episodes::Episode>& episodes, const std::map<std::string, int>& floors_of_building) {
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

// The manifest set.json of a cached copy, read when it is this version's manifest of `name`;
// empty when there is none or it is another version's or set's, which is made again.
struct Manifest {
  double cross_floor_share = 0;
  std::vector<std::pair<std::string, int>> buildings;  // file, floors
  std::map<std::string, int> floors_of;                // building name -> floors
};

// A manifest of this version whose fields are malformed throws json_fields::FieldError
// naming the file and the field: the copy was written by this code, so something damaged it.
std::optional<Manifest> read_manifest(const std::string& path, const std::string& name) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  const json m = json::parse(in, nullptr, false);
  if (m.is_discarded() || !m.is_object()) return std::nullopt;
  const json_fields::Field root(m, path);
  const auto version = root.optional("version");
  if (!version || !version->value().is_number_integer() || version->value().get<long long>() != kSetVersion)
    return std::nullopt;
  if (root["set"].non_empty_text() != name) return std::nullopt;
  Manifest manifest;
  manifest.cross_floor_share = root["cross_floor_share"].number(0.0, 1.0);
  for (const auto& b : root["buildings"].items()) {
    const std::string file = b["file"].non_empty_text();
    const int floors = static_cast<int>(b["floors"].integer(1, 99));
    manifest.buildings.emplace_back(file, floors);
    manifest.floors_of[b["name"].non_empty_text()] = floors;
  }
  return manifest;
}

// A cached copy is reused only when it is of this version and was made with these options.
std::optional<SetInfo> cached_set(const std::string& name, const SetInfo& where, const SetOptions& options) {
  const auto manifest = read_manifest(where.directory + "/set.json", name);
  if (!manifest || manifest->cross_floor_share != options.cross_floor_share) return std::nullopt;
  std::vector<episodes::Episode> lines;
  try {
    lines = episodes::read_episodes(where.episodes_path);
  } catch (const json_fields::FieldError&) {
    return std::nullopt;  // a damaged copy is made again
  }
  SetInfo info = where;
  for (const auto& [file, floors] : manifest->buildings) info.building_paths.push_back(info.directory + "/" + file);
  info.episode_count = static_cast<int>(lines.size());
  info.difficulty = difficulty_of(lines, manifest->floors_of);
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
  try {
    if (auto cached = cached_set(name, info, options)) return *cached;
  } catch (const json_fields::FieldError& e) {
    return unexpected(std::string(e.what()) + " (the set's cached copy is damaged: delete " + info.directory +
                      " and it is made again)");
  }
  std::map<std::string, int> floors_of;
  std::vector<episodes::Episode> all;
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
  for (const auto& e : all) out << episodes::to_json_line(e) << "\n";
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

}  // namespace fsnav::sim_bridge
