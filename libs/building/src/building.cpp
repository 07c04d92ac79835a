#include "fsnav/building/building.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "fsnav/common/image.hpp"

namespace fsnav::building {

Mask make_mask(int rows, int cols, uint8_t value) {
  Mask m;
  m.rows = rows;
  m.cols = cols;
  m.cells.assign(static_cast<size_t>(rows) * cols, value);
  return m;
}

double ObjectBox::distance_to(double x, double y) const {
  const double dx = std::max({x_min - x, 0.0, x - x_max});
  const double dy = std::max({y_min - y, 0.0, y - y_max});
  return std::hypot(dx, dy);
}

double Stair::length() const { return std::hypot(top_x - bottom_x, top_y - bottom_y); }

double Stair::along(double x, double y) const {
  const double len = length();
  return ((x - bottom_x) * (top_x - bottom_x) + (y - bottom_y) * (top_y - bottom_y)) / (len * len);
}

double Stair::lateral(double x, double y) const {
  const double len = length();
  return (-(x - bottom_x) * (top_y - bottom_y) + (y - bottom_y) * (top_x - bottom_x)) / len;
}

bool Stair::contains(double x, double y) const {
  const double t = along(x, y);
  return t >= 0.0 && t <= 1.0 && std::abs(lateral(x, y)) <= 0.5 * width_m;
}

bool Floor::navigable_at(double x, double y) const {
  const Cell c = grid.world_to_cell(x, y);
  return navigable.get(c.row, c.col) != 0;
}

std::string Floor::room_at(const Cell& cell) const {
  const uint8_t index = rooms.get(cell.row, cell.col);
  return index < room_types.size() ? room_types[index] : "none";
}

const Floor* Building::floor(int index) const {
  for (const auto& f : floors)
    if (f.index == index) return &f;
  return nullptr;
}

Floor* Building::floor(int index) {
  for (auto& f : floors)
    if (f.index == index) return &f;
  return nullptr;
}

std::vector<size_t> Building::instances_of(const std::string& category) const {
  std::vector<size_t> out;
  for (size_t i = 0; i < objects.size(); ++i)
    if (objects[i].category == category) out.push_back(i);
  return out;
}

const std::vector<int>& Floor::objects_at(int r, int c) const {
  static const std::vector<int> kNone;
  if (!navigable.inside(r, c)) return kNone;
  const int32_t slot = object_slot[static_cast<size_t>(r) * cols() + c];
  return slot < 0 ? kNone : slot_objects[static_cast<size_t>(slot)];
}

void derive_masks(Building& building) {
  std::vector<std::vector<std::vector<int>>> covering(building.floors.size());
  for (size_t f = 0; f < building.floors.size(); ++f) covering[f].resize(building.floors[f].navigable.cells.size());
  for (size_t i = 0; i < building.objects.size(); ++i) {
    const ObjectBox& o = building.objects[i];
    const Floor* floor = building.floor(o.floor);
    if (!floor) continue;
    auto& cells = covering[static_cast<size_t>(floor - building.floors.data())];
    // A cell belongs to a box when its centre lies inside the box.
    const double res = floor->grid.resolution;
    const int c0 = static_cast<int>(std::ceil((o.x_min - floor->grid.origin_x) / res - 0.5));
    const int c1 = static_cast<int>(std::floor((o.x_max - floor->grid.origin_x) / res - 0.5));
    const int r0 = static_cast<int>(std::ceil((o.y_min - floor->grid.origin_y) / res - 0.5));
    const int r1 = static_cast<int>(std::floor((o.y_max - floor->grid.origin_y) / res - 0.5));
    for (int r = std::max(r0, 0); r <= std::min(r1, floor->rows() - 1); ++r)
      for (int c = std::max(c0, 0); c <= std::min(c1, floor->cols() - 1); ++c)
        cells[static_cast<size_t>(r) * floor->cols() + c].push_back(static_cast<int>(i));
  }
  for (size_t f = 0; f < building.floors.size(); ++f) {
    Floor& floor = building.floors[f];
    floor.object_slot.assign(floor.navigable.cells.size(), -1);
    floor.slot_objects.clear();
    std::map<std::vector<int>, int32_t> slots;
    for (size_t k = 0; k < covering[f].size(); ++k) {
      if (covering[f][k].empty()) continue;
      auto [it, added] = slots.emplace(covering[f][k], static_cast<int32_t>(floor.slot_objects.size()));
      if (added) floor.slot_objects.push_back(covering[f][k]);
      floor.object_slot[k] = it->second;
    }
    if (!floor.solid.cells.empty()) continue;
    floor.solid = make_mask(floor.rows(), floor.cols(), 0);
    for (size_t k = 0; k < floor.solid.cells.size(); ++k)
      floor.solid.cells[k] = (floor.navigable.cells[k] == 0 && floor.object_slot[k] < 0) ? 1 : 0;
  }
}

namespace {
Expected<std::string, std::string> write_mask(const Mask& mask, const std::string& path, bool binary) {
  Image image = make_image(mask.cols, mask.rows, 1);
  for (size_t k = 0; k < mask.cells.size(); ++k) image.pixels[k] = binary ? (mask.cells[k] ? 255 : 0) : mask.cells[k];
  if (!fsnav::write_file(path, encode_png(image))) return unexpected("cannot write '" + path + "'");
  return path;
}
}  // namespace

Expected<std::string, std::string> write_building(const Building& b, const std::string& dir) {
  using nlohmann::json;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return unexpected("cannot create folder '" + dir + "': " + ec.message());
  json doc{{"format", kBuildingFormat}, {"name", b.name},          {"source", b.source},
           {"license", b.license},      {"resolution_m", b.resolution_m}, {"wall_height_m", b.wall_height_m}};
  json floors = json::array();
  for (const auto& f : b.floors) {
    const std::string stem = b.name + ".f" + std::to_string(f.index);
    json jf{{"index", f.index},
            {"elevation_m", f.elevation_m},
            {"origin_m", {f.grid.origin_x, f.grid.origin_y}},
            {"navigable", stem + ".nav.png"},
            {"solid", stem + ".solid.png"},
            {"rooms", stem + ".rooms.png"},
            {"room_types", f.room_types}};
    for (const auto& [mask, suffix, binary] : {std::tuple{&f.navigable, ".nav.png", true}, std::tuple{&f.solid, ".solid.png", true},
                                               std::tuple{&f.rooms, ".rooms.png", false}}) {
      auto written = write_mask(*mask, dir + "/" + stem + suffix, binary);
      if (!written) return unexpected(written.error());
    }
    floors.push_back(jf);
  }
  doc["floors"] = floors;
  json objects = json::array();
  for (const auto& o : b.objects)
    objects.push_back({{"id", o.id}, {"category", o.category}, {"floor", o.floor},
                       {"box_m", {o.x_min, o.y_min, o.x_max, o.y_max}}, {"z_m", {o.z_min, o.z_max}}});
  doc["objects"] = objects;
  json stairs = json::array();
  for (const auto& s : b.stairs)
    stairs.push_back({{"id", s.id}, {"lower_floor", s.lower_floor}, {"upper_floor", s.upper_floor},
                      {"bottom_m", {s.bottom_x, s.bottom_y}}, {"top_m", {s.top_x, s.top_y}}, {"width_m", s.width_m}});
  doc["stairs"] = stairs;
  const std::string path = dir + "/" + b.name + ".json";
  const std::string text = doc.dump(1);
  if (!fsnav::write_file(path, std::vector<uint8_t>(text.begin(), text.end()))) return unexpected("cannot write '" + path + "'");
  return path;
}

}  // namespace fsnav::building
