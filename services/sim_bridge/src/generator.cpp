#include "fsnav/sim_bridge/generator.hpp"

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>

#include "fsnav/building/categories.hpp"
#include "fsnav/sim_bridge/rng.hpp"

namespace fsnav::sim_bridge {

namespace {

constexpr double kRes = 0.05;
constexpr double kWall = 0.1;       // wall thickness
constexpr double kCorridor = 2.4;   // corridor width (room for a 1 m ramp beside a passage)
constexpr double kDoor = 0.9;
constexpr double kRampLength = 3.0;
constexpr double kRampWidth = 1.0;
constexpr double kLanding = 1.5;    // free corridor between the outer wall and the ramp's top

struct Rect {
  double x0, y0, x1, y1;
  bool contains(double x, double y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
  bool overlaps(const Rect& o, double margin = 0) const {
    return x0 < o.x1 + margin && o.x0 < x1 + margin && y0 < o.y1 + margin && o.y0 < y1 + margin;
  }
  double w() const { return x1 - x0; }
  double h() const { return y1 - y0; }
};

struct Room {
  Rect area;  // interior (inside the walls)
  std::string type;
  bool corridor_below;  // the corridor is on the room's low-y side
};

// Everything drawn on one floor before the masks are made.
struct FloorPlan {
  std::vector<Rect> solids;     // walls
  std::vector<Rect> openings;   // doors cut through walls (drawn after the walls)
  std::vector<Rect> keep_free;  // no furniture here (door approaches, ramps, landings)
  std::vector<Room> rooms;
};

class FloorGrid {
 public:
  FloorGrid(int rows, int cols) : rows_(rows), cols_(cols), cells_(static_cast<size_t>(rows) * cols, 0) {}
  void fill(const Rect& r, uint8_t v) {
    const int c0 = std::max(0, static_cast<int>(std::floor(r.x0 / kRes + 1e-9)));
    const int c1 = std::min(cols_, static_cast<int>(std::ceil(r.x1 / kRes - 1e-9)));
    const int r0 = std::max(0, static_cast<int>(std::floor(r.y0 / kRes + 1e-9)));
    const int r1 = std::min(rows_, static_cast<int>(std::ceil(r.y1 / kRes - 1e-9)));
    for (int rr = r0; rr < r1; ++rr)
      for (int cc = c0; cc < c1; ++cc) cells_[static_cast<size_t>(rr) * cols_ + cc] = v;
  }
  std::vector<uint8_t>& cells() { return cells_; }

 private:
  int rows_, cols_;
  std::vector<uint8_t> cells_;
};

// Splits [lo, hi] into pieces of roughly `min_w`..`max_w`.
std::vector<double> split_points(double lo, double hi, double min_w, double max_w, Rng& rng) {
  std::vector<double> cuts{lo};
  double at = lo;
  while (hi - at > max_w) {
    const double w = rng.uniform(min_w, max_w);
    if (hi - (at + w) < min_w) break;
    at += w;
    cuts.push_back(at);
  }
  cuts.push_back(hi);
  return cuts;
}

std::vector<std::string> room_types_for(int floor, size_t count, Rng& rng) {
  // Ground floors hold the day rooms; upper floors bedrooms and bathrooms.
  std::vector<std::string> must = floor == 0 ? std::vector<std::string>{"living_room", "kitchen", "bathroom", "dining_room"}
                                             : std::vector<std::string>{"bedroom", "bathroom", "bedroom"};
  const std::vector<std::string> extra = floor == 0 ? std::vector<std::string>{"office", "laundry", "bedroom", "garage", "gym", "bathroom"}
                                                    : std::vector<std::string>{"bedroom", "office", "bathroom", "laundry", "gym", "living_room"};
  std::vector<std::string> out;
  for (size_t i = 0; i < count; ++i) out.push_back(i < must.size() ? must[i] : extra[rng.below(extra.size())]);
  // Shuffle (Fisher–Yates) so that the kitchen is not always the first room.
  for (size_t i = out.size(); i > 1; --i) std::swap(out[i - 1], out[rng.below(i)]);
  return out;
}

}  // namespace

namespace {

class BuildingMaker {
 public:
  explicit BuildingMaker(const GeneratorParams& p) : p_(p), rng_(p.seed) {
    rows_ = static_cast<int>(std::lround(p.depth_m / kRes));
    cols_ = static_cast<int>(std::lround(p.width_m / kRes));
    corridor_ = Rect{kWall, 0, p.width_m - kWall, 0};
    const double mid = rng_.uniform(0.4, 0.6) * p.depth_m;
    corridor_.y0 = std::round((mid - kCorridor / 2) / kRes) * kRes;
    corridor_.y1 = corridor_.y0 + kCorridor;
  }

  building::Building make() {
    building::Building b;
    b.name = p_.name;
    b.source = "fsnav procedural generator, seed " + std::to_string(p_.seed);
    b.license = "generated; no restrictions";
    b.resolution_m = kRes;
    b.wall_height_m = 2.5;
    // Stairs: floor f -> f+1 at the corridor's low-x end for even f, high-x end for odd f.
    for (int f = 0; f + 1 < p_.floors; ++f) b.stairs.push_back(make_stair(f));
    for (int f = 0; f < p_.floors; ++f) make_floor(b, f);
    return b;
  }

 private:
  building::Stair make_stair(int lower) const {
    const bool low_end = lower % 2 == 0;
    const double y = corridor_.y0 + kRampWidth / 2;
    const double top_x = low_end ? corridor_.x0 + kLanding : corridor_.x1 - kLanding;
    const double bottom_x = low_end ? top_x + kRampLength : top_x - kRampLength;
    return building::Stair{lower + 1, lower, lower + 1, bottom_x, y, top_x, y, kRampWidth};
  }

  Rect ramp_rect(const building::Stair& s) const {
    return Rect{std::min(s.bottom_x, s.top_x), corridor_.y0, std::max(s.bottom_x, s.top_x), corridor_.y0 + kRampWidth};
  }

  void make_floor(building::Building& b, int f) {
    FloorPlan plan;
    const double W = p_.width_m, D = p_.depth_m;
    // Outer walls.
    plan.solids.push_back({0, 0, W, kWall});
    plan.solids.push_back({0, D - kWall, W, D});
    plan.solids.push_back({0, 0, kWall, D});
    plan.solids.push_back({W - kWall, 0, W, D});
    // Corridor walls.
    plan.solids.push_back({0, corridor_.y0 - kWall, W, corridor_.y0});
    plan.solids.push_back({0, corridor_.y1, W, corridor_.y1 + kWall});
    plan.rooms.push_back({corridor_, "hallway", false});
    stairs_on_floor(b, f, plan);
    // Rooms on both sides, split along x, sometimes along y.
    std::vector<Room> rooms;
    for (const bool below : {true, false}) {
      const double y0 = below ? kWall : corridor_.y1 + kWall, y1 = below ? corridor_.y0 - kWall : D - kWall;
      const auto cuts = split_points(kWall, W - kWall, 2.8, 5.0, rng_);
      for (size_t i = 0; i + 1 < cuts.size(); ++i) {
        const double x0 = i == 0 ? cuts[i] : cuts[i] + kWall / 2, x1 = i + 2 == cuts.size() ? cuts[i + 1] : cuts[i + 1] - kWall / 2;
        if (i + 2 < cuts.size()) plan.solids.push_back({cuts[i + 1] - kWall / 2, y0, cuts[i + 1] + kWall / 2, y1});
        rooms.push_back({{x0, y0, x1, y1}, "", !below});
      }
    }
    const auto types = room_types_for(f, rooms.size(), rng_);
    for (size_t i = 0; i < rooms.size(); ++i) {
      rooms[i].type = types[i];
      add_door_to_corridor(rooms[i], plan);
    }
    // A few doors between neighbouring rooms on the same side.
    for (size_t i = 0; i + 1 < rooms.size(); ++i) {
      const Room& a = rooms[i];
      const Room& c = rooms[i + 1];
      if (a.corridor_below != c.corridor_below || !rng_.chance(0.3)) continue;
      const double wall_x = 0.5 * (a.area.x1 + c.area.x0);
      const double y = rng_.uniform(a.area.y0 + 0.3, a.area.y1 - kDoor - 0.3);
      plan.openings.push_back({wall_x - kWall, y, wall_x + kWall, y + kDoor});
      plan.keep_free.push_back({wall_x - 0.8, y - 0.1, wall_x + 0.8, y + kDoor + 0.1});
    }
    for (auto& r : rooms) plan.rooms.push_back(r);
    building::Floor floor;
    floor.index = f;
    floor.elevation_m = f * p_.floor_height_m;
    floor.grid = GridTransform{0.0, 0.0, kRes};
    rasterise(b, f, plan, floor);
    b.floors.push_back(std::move(floor));
  }

  void stairs_on_floor(const building::Building& b, int f, FloorPlan& plan) {
    for (const building::Stair& s : b.stairs) {
      if (s.lower_floor != f && s.upper_floor != f) continue;
      const Rect ramp = ramp_rect(s);
      const bool up_here = s.lower_floor == f;  // this floor holds the ramp's bottom
      // Railing between the ramp and the rest of the corridor.
      plan.solids.push_back({ramp.x0, ramp.y1, ramp.x1, ramp.y1 + kWall});
      // The closed end: beyond the top on the lower floor, beyond the bottom on the upper one.
      const double closed_x = up_here ? s.top_x : s.bottom_x;
      const double dir = (up_here ? s.top_x - s.bottom_x : s.bottom_x - s.top_x) > 0 ? 1 : -1;
      plan.solids.push_back({std::min(closed_x, closed_x + dir * kWall), ramp.y0, std::max(closed_x, closed_x + dir * kWall), ramp.y1 + kWall});
      plan.keep_free.push_back({ramp.x0 - kLanding, corridor_.y0, ramp.x1 + kLanding, corridor_.y1});
    }
  }

  void add_door_to_corridor(const Room& room, FloorPlan& plan) {
    // On the ramp side of the corridor, doors open onto a landing or beyond the ramps.
    std::vector<std::pair<double, double>> allowed{{room.area.x0 + 0.2, room.area.x1 - kDoor - 0.2}};
    if (!room.corridor_below) {
      const double a = corridor_.x0, c = corridor_.x1;
      allowed = {{a + 0.1, a + kLanding - kDoor - 0.1},
                 {a + kLanding + kRampLength + 0.2, c - kLanding - kRampLength - kDoor - 0.2},
                 {c - kLanding + 0.1, c - kDoor - 0.1}};
      for (auto& [lo, hi] : allowed) lo = std::max(lo, room.area.x0 + 0.2), hi = std::min(hi, room.area.x1 - kDoor - 0.2);
    }
    std::vector<std::pair<double, double>> usable;
    for (const auto& range : allowed)
      if (range.second >= range.first) usable.push_back(range);
    if (usable.empty()) return;  // reached through a neighbour, or dropped with its region
    const auto [lo, hi] = usable[rng_.below(usable.size())];
    const double x = std::round(rng_.uniform(lo, hi) / kRes) * kRes;
    const double wall_y0 = room.corridor_below ? corridor_.y1 : corridor_.y0 - kWall;
    plan.openings.push_back({x, wall_y0 - 0.01, x + kDoor, wall_y0 + kWall + 0.01});
    plan.keep_free.push_back({x - 0.3, wall_y0 - 1.0, x + kDoor + 0.3, wall_y0 + kWall + 1.0});
  }

  void rasterise(building::Building& b, int f, FloorPlan& plan, building::Floor& floor) {
    FloorGrid solid(rows_, cols_), rooms(rows_, cols_);
    for (const Rect& r : plan.solids) solid.fill(r, 1);
    for (const Rect& r : plan.openings) solid.fill(r, 0);
    // Ramps stay free on both floors (their railings and end walls are drawn above).
    for (const building::Stair& s : b.stairs)
      if (s.lower_floor == f || s.upper_floor == f) {
        const Rect ramp = ramp_rect(s);
        const double lo = std::min(s.top_x, s.bottom_x), hi = std::max(s.top_x, s.bottom_x);
        solid.fill({lo + kWall, ramp.y0, hi - kWall, ramp.y1}, 0);
      }
    floor.room_types = {"none"};
    for (const Room& room : plan.rooms) {
      auto it = std::find(floor.room_types.begin(), floor.room_types.end(), room.type);
      if (it == floor.room_types.end()) it = floor.room_types.insert(floor.room_types.end(), room.type);
      rooms.fill(room.area, static_cast<uint8_t>(it - floor.room_types.begin()));
    }
    for (const Room& room : plan.rooms)
      if (room.type != "hallway") furnish(b, f, room, plan);
    floor.solid = building::make_mask(rows_, cols_);
    floor.solid.cells = std::move(solid.cells());
    floor.rooms = building::make_mask(rows_, cols_);
    floor.rooms.cells = std::move(rooms.cells());
    floor.navigable = navigable_from(b, f, floor.solid);
  }

  // Places furniture by the co-occurrence table, small objects on tables, and clutter.
  void furnish(building::Building& b, int f, const Room& room, const FloorPlan& plan) {
    std::vector<Rect> placed;
    auto fits = [&](const Rect& r) {
      if (r.x0 < room.area.x0 || r.y0 < room.area.y0 || r.x1 > room.area.x1 || r.y1 > room.area.y1) return false;
      for (const Rect& k : plan.keep_free)
        if (r.overlaps(k)) return false;
      for (const Rect& o : placed)
        if (r.overlaps(o, 0.45)) return false;  // leave a passage between pieces
      return true;
    };
    auto add = [&](const std::string& category, const Rect& r, double z0, double z1) {
      b.objects.push_back({static_cast<int>(b.objects.size()) + 1, category, f, r.x0, r.y0, r.x1, r.y1, z0, z1});
    };
    std::vector<Rect> surfaces;  // tables and counters, for small objects
    for (const auto& category : building::known_categories()) {
      const double p = building::room_affinity(room.type, category);
      if (p <= 0 || !rng_.chance(p)) continue;
      const building::CategoryShape shape = building::category_shape(category);
      const int copies = category == "chair" && room.type == "dining_room" ? 4 : 1;
      for (int copy = 0; copy < copies; ++copy)
        for (int attempt = 0; attempt < 25; ++attempt) {
          Rect r = shape.against_wall ? against_wall(room, shape) : free_standing(room, shape);
          if (shape.depth_m <= 0.1) {  // wall-mounted: never blocks, only avoid doors
            bool clear = true;
            for (const Rect& k : plan.keep_free) clear = clear && !r.overlaps(k);
            if (!clear) continue;
            add(category, r, shape.z_min_m, shape.z_max_m);
            break;
          }
          if (!fits(r)) continue;
          placed.push_back(r);
          add(category, r, shape.z_min_m, shape.z_max_m);
          if (category == "table" || category == "dining_table" || category == "counter") surfaces.push_back(r);
          break;
        }
    }
    static const std::vector<std::string> kSmall{"cup", "book", "bottle", "vase"};
    for (const Rect& s : surfaces) {
      const int n = static_cast<int>(rng_.below(3));
      for (int i = 0; i < n; ++i) {
        const std::string& category = kSmall[rng_.below(kSmall.size())];
        const building::CategoryShape shape = building::category_shape(category);
        const double x = rng_.uniform(s.x0, s.x1 - shape.width_m), y = rng_.uniform(s.y0, s.y1 - shape.depth_m);
        const double top = category == "counter" ? 0.9 : 0.75;
        add(category, {x, y, x + shape.width_m, y + shape.depth_m}, top, top + (shape.z_max_m - shape.z_min_m));
      }
    }
    const int clutter = static_cast<int>(rng_.below(static_cast<uint64_t>(p_.clutter_per_room_max + 1)));
    for (int i = 0; i < clutter; ++i)
      for (int attempt = 0; attempt < 10; ++attempt) {
        const Rect r = free_standing(room, building::category_shape("clutter"));
        if (!fits(r)) continue;
        placed.push_back(r);
        add("clutter", r, 0.0, rng_.uniform(0.2, 0.45));
        break;
      }
  }

  Rect free_standing(const Room& room, const building::CategoryShape& s) {
    const bool turn = rng_.chance(0.5);
    const double w = turn ? s.depth_m : s.width_m, d = turn ? s.width_m : s.depth_m;
    const double x = rng_.uniform(room.area.x0 + 0.5, std::max(room.area.x0 + 0.5, room.area.x1 - w - 0.5));
    const double y = rng_.uniform(room.area.y0 + 0.5, std::max(room.area.y0 + 0.5, room.area.y1 - d - 0.5));
    return snap({x, y, x + w, y + d});
  }

  Rect against_wall(const Room& room, const building::CategoryShape& s) {
    const int side = static_cast<int>(rng_.below(4));
    const Rect& a = room.area;
    const double w = s.width_m, d = s.depth_m;
    if (side < 2) {  // a wall along x (low or high y)
      const double x = rng_.uniform(a.x0, std::max(a.x0, a.x1 - w));
      return snap(side == 0 ? Rect{x, a.y0, x + w, a.y0 + d} : Rect{x, a.y1 - d, x + w, a.y1});
    }
    const double y = rng_.uniform(a.y0, std::max(a.y0, a.y1 - w));
    return snap(side == 2 ? Rect{a.x0, y, a.x0 + d, y + w} : Rect{a.x1 - d, y, a.x1, y + w});
  }

  static Rect snap(Rect r) {
    auto q = [](double v) { return std::round(v / kRes) * kRes; };
    return {q(r.x0), q(r.y0), std::max(q(r.x1), q(r.x0) + kRes), std::max(q(r.y1), q(r.y0) + kRes)};
  }

  // Free floor (no wall, no furniture standing on the floor) eroded by the agent radius,
  // then only the largest connected region over all floors is kept.
  building::Mask navigable_from(const building::Building& b, int f, const building::Mask& solid) const {
    building::Mask blocked = solid;
    for (const building::ObjectBox& o : b.objects) {
      if (o.floor != f || std::min(o.x_max - o.x_min, o.y_max - o.y_min) <= 0.1 + 1e-9) continue;  // wall-mounted
      const int c0 = static_cast<int>(std::floor(o.x_min / kRes + 1e-9)), c1 = static_cast<int>(std::ceil(o.x_max / kRes - 1e-9));
      const int r0 = static_cast<int>(std::floor(o.y_min / kRes + 1e-9)), r1 = static_cast<int>(std::ceil(o.y_max / kRes - 1e-9));
      for (int r = std::max(0, r0); r < std::min(rows_, r1); ++r)
        for (int c = std::max(0, c0); c < std::min(cols_, c1); ++c) blocked.at(r, c) = 1;
    }
    building::Mask nav = building::make_mask(rows_, cols_, 1);
    const double radius_cells = p_.agent_radius_m / kRes;
    const int reach = static_cast<int>(std::ceil(radius_cells));
    for (int r = 0; r < rows_; ++r)
      for (int c = 0; c < cols_; ++c) {
        if (!blocked.at(r, c)) continue;
        for (int dr = -reach; dr <= reach; ++dr)
          for (int dc = -reach; dc <= reach; ++dc)
            if (dr * dr + dc * dc <= radius_cells * radius_cells + 1e-9 && nav.inside(r + dr, c + dc)) nav.at(r + dr, c + dc) = 0;
      }
    return nav;
  }

  const GeneratorParams& p_;
  Rng rng_;
  int rows_ = 0, cols_ = 0;
  Rect corridor_{};
};

// Keeps only the navigable cells connected (8-neighbours, through stair ramps) to the
// largest region, so every start the sampler picks can reach every reachable goal.
void keep_largest_region(building::Building& b) {
  std::vector<std::vector<int>> label;
  for (const auto& f : b.floors) label.emplace_back(f.navigable.cells.size(), -1);
  std::vector<size_t> sizes;
  for (size_t p = 0; p < b.floors.size(); ++p)
    for (size_t k = 0; k < label[p].size(); ++k) {
      if (!b.floors[p].navigable.cells[k] || label[p][k] >= 0) continue;
      const int id = static_cast<int>(sizes.size());
      size_t count = 0;
      std::queue<std::pair<size_t, size_t>> open;
      open.push({p, k});
      label[p][k] = id;
      while (!open.empty()) {
        const auto [fp, kk] = open.front();
        open.pop();
        ++count;
        const building::Floor& fl = b.floors[fp];
        const int r = static_cast<int>(kk / fl.cols()), c = static_cast<int>(kk % fl.cols());
        auto visit = [&](size_t q, int rr, int cc) {
          const building::Floor& fq = b.floors[q];
          if (!fq.navigable.get(rr, cc)) return;
          const size_t kq = static_cast<size_t>(rr) * fq.cols() + cc;
          if (label[q][kq] >= 0) return;
          label[q][kq] = id;
          open.push({q, kq});
        };
        for (int dr = -1; dr <= 1; ++dr)
          for (int dc = -1; dc <= 1; ++dc)
            if (dr || dc) visit(fp, r + dr, c + dc);
        const auto centre = fl.grid.cell_center({r, c});
        for (const building::Stair& s : b.stairs) {
          if (!s.contains(centre.x(), centre.y())) continue;
          for (size_t q = 0; q < b.floors.size(); ++q)
            if (q != fp && (b.floors[q].index == s.lower_floor || b.floors[q].index == s.upper_floor) &&
                (fl.index == s.lower_floor || fl.index == s.upper_floor))
              visit(q, r, c);
        }
      }
      sizes.push_back(count);
    }
  if (sizes.empty()) return;
  const int keep = static_cast<int>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  for (size_t p = 0; p < b.floors.size(); ++p)
    for (size_t k = 0; k < label[p].size(); ++k)
      if (label[p][k] != keep) b.floors[p].navigable.cells[k] = 0;
}

}  // namespace

building::Building generate_building(const GeneratorParams& params) {
  if (params.floors < 1 || params.floors > 3)
    throw std::invalid_argument("generator: floors = " + std::to_string(params.floors) + ": allowed 1..3");
  if (params.width_m < 2 * (kLanding + kRampLength) + 3 || params.width_m > 80)
    throw std::invalid_argument("generator: width_m = " + std::to_string(params.width_m) + ": allowed 12..80");
  if (params.depth_m < 8 || params.depth_m > 60)
    throw std::invalid_argument("generator: depth_m = " + std::to_string(params.depth_m) + ": allowed 8..60");
  building::Building b = BuildingMaker(params).make();
  keep_largest_region(b);
  building::derive_masks(b);
  return b;
}

}  // namespace fsnav::sim_bridge
