// The seeded episode samplers: fsnav's stratified one (difficulty bins, a cross-floor quota)
// and SemExp's for Gibson.
#include "fsnav/sim_bridge/episode_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "fsnav/sim_bridge/navigation.hpp"
#include "fsnav/sim_bridge/rng.hpp"

namespace fsnav::sim_bridge {

bool goal_only_on_other_floors(const building::Building& building, const std::string& category, int floor) {
  bool anywhere = false;
  for (const building::ObjectBox& o : building.objects) {
    if (o.category != category) continue;
    if (o.floor == floor) return false;
    anywhere = true;
  }
  return anywhere;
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
std::optional<episodes::Episode> sample_start(const building::Building& building, const SamplerGoal& goal, const StartCells& starts,
                                          const std::vector<int>& floors, int bin, int n, Rng& rng) {
  std::optional<episodes::Episode> any_valid;
  for (int attempt = 0; attempt < 400; ++attempt) {
    const auto start = starts.draw(floors, rng);
    if (!start) break;
    const float d = goal.field.distance.at(start->floor, start->cell);
    if (!std::isfinite(d) || d < 1.0f) continue;
    const auto centre = building.floor(start->floor)->grid.cell_center(start->cell);
    episodes::Episode e{building.name + ":" + std::to_string(n), building.name, goal.category, start->floor, centre.x(),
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

std::vector<episodes::Episode> sample_episodes(const building::Building& building, const std::vector<std::string>& categories,
                                              int count, uint64_t seed, int cross_floor_count) {
  Rng rng(seed);
  const std::vector<SamplerGoal> goals = sampler_goals(building, categories);
  std::vector<episodes::Episode> out;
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

std::vector<episodes::Episode> sample_semexp_episodes(const building::Building& building,
                                                     const std::vector<std::string>& categories, int count, uint64_t seed,
                                                     double min_distance_m,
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
  std::vector<episodes::Episode> out;
  if (goals.empty()) return out;
  for (int n = 0; n < count; ++n) {
    const Goal& goal = goals[rng.below(goals.size())];
    const FloorCell& start = goal.starts[rng.below(goal.starts.size())];
    const auto centre = building.floor(start.floor)->grid.cell_center(start.cell);
    episodes::Episode e{building.name + ":" + std::to_string(n), building.name, goal.category, start.floor, centre.x(),
                    centre.y(), rng.uniform(-M_PI, M_PI), goal.to_success.at(start.floor, start.cell), episodes::kRuleFootprint};
    e.cross_floor = goal_only_on_other_floors(building, goal.category, start.floor);
    out.push_back(std::move(e));
  }
  return out;
}
}  // namespace fsnav::sim_bridge
