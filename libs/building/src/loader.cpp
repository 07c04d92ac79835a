// Loader of `fsnav-building/1` files. Every rejection names the file, the field (as a
// JSON path such as objects[3].box_m) and the problem.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "fsnav/building/building.hpp"
#include "fsnav/building/categories.hpp"
#include "fsnav/common/image.hpp"

namespace fsnav::building {

namespace {

using nlohmann::json;

struct LoadError {
  std::string message;
};

// Reads typed fields of one JSON object and throws LoadError naming file and field.
class Fields {
 public:
  Fields(const std::string& file, const json& node, std::string path) : file_(file), node_(node), path_(std::move(path)) {
    if (!node_.is_object()) fail("", "must be a JSON object");
  }

  [[noreturn]] void fail(const std::string& key, const std::string& problem) const {
    throw LoadError{file_ + ": field '" + name(key) + "': " + problem};
  }
  std::string name(const std::string& key) const {
    if (key.empty()) return path_.empty() ? "(document)" : path_;
    return path_.empty() ? key : path_ + "." + key;
  }
  bool has(const std::string& key) const { return node_.contains(key); }

  const json& require(const std::string& key) const {
    if (!node_.contains(key)) fail(key, "missing");
    return node_.at(key);
  }
  std::string string(const std::string& key) const {
    const json& v = require(key);
    if (!v.is_string()) fail(key, "must be a string, got " + v.dump());
    return v.get<std::string>();
  }
  std::string string_or(const std::string& key, const std::string& fallback) const {
    return has(key) ? string(key) : fallback;
  }
  double number(const std::string& key) const {
    const json& v = require(key);
    if (!v.is_number()) fail(key, "must be a number, got " + v.dump());
    return v.get<double>();
  }
  double positive(const std::string& key) const {
    const double v = number(key);
    if (!(v > 0)) fail(key, "must be > 0, got " + std::to_string(v));
    return v;
  }
  int integer(const std::string& key) const {
    const json& v = require(key);
    if (!v.is_number_integer()) fail(key, "must be an integer, got " + v.dump());
    return v.get<int>();
  }
  std::vector<double> numbers(const std::string& key, size_t count) const {
    const json& v = require(key);
    if (!v.is_array() || v.size() != count) fail(key, "must be an array of " + std::to_string(count) + " numbers, got " + v.dump());
    std::vector<double> out;
    for (const auto& e : v) {
      if (!e.is_number()) fail(key, "must be an array of " + std::to_string(count) + " numbers, got " + v.dump());
      out.push_back(e.get<double>());
    }
    return out;
  }
  const json& array(const std::string& key) const {
    const json& v = require(key);
    if (!v.is_array()) fail(key, "must be an array");
    return v;
  }
  const std::string& file() const { return file_; }

 private:
  const std::string& file_;
  const json& node_;
  std::string path_;
};

std::string indexed(const std::string& list, size_t i) { return list + "[" + std::to_string(i) + "]"; }

Mask read_mask(const Fields& f, const std::string& key, const std::filesystem::path& dir, const std::string& file_name) {
  const std::string png_path = (dir / file_name).string();
  auto bytes = fsnav::read_file(png_path);
  if (!bytes) f.fail(key, "cannot read PNG '" + png_path + "': " + bytes.error());
  auto image = decode_image(*bytes);
  if (!image) f.fail(key, "PNG '" + png_path + "': " + image.error());
  if (image->channels != 1) f.fail(key, "PNG '" + png_path + "' must be 8-bit grey, has " + std::to_string(image->channels) + " channels");
  Mask mask;
  mask.rows = image->height;
  mask.cols = image->width;
  mask.cells = std::move(image->pixels);
  return mask;
}

std::string size_text(const Mask& m) { return std::to_string(m.cols) + "x" + std::to_string(m.rows); }

Floor read_floor(const Fields& f, const std::filesystem::path& dir, double resolution) {
  Floor floor;
  floor.index = f.integer("index");
  floor.elevation_m = f.number("elevation_m");
  const auto origin = f.numbers("origin_m", 2);
  floor.grid = GridTransform{origin[0], origin[1], resolution};
  floor.navigable_file = f.string("navigable");
  floor.navigable = read_mask(f, "navigable", dir, floor.navigable_file);
  if (floor.navigable.rows == 0 || floor.navigable.cols == 0) f.fail("navigable", "PNG is empty");
  for (auto& v : floor.navigable.cells) {
    if (v != 0 && v != 255) f.fail("navigable", "PNG '" + floor.navigable_file + "' must hold only 0 and 255, found " + std::to_string(v));
    v = v ? 1 : 0;
  }
  if (f.has("solid")) {
    floor.solid_file = f.string("solid");
    floor.solid = read_mask(f, "solid", dir, floor.solid_file);
    if (floor.solid.rows != floor.navigable.rows || floor.solid.cols != floor.navigable.cols)
      f.fail("solid", "PNG '" + floor.solid_file + "' is " + size_text(floor.solid) + " but the navigable PNG is " +
                          size_text(floor.navigable));
    for (auto& v : floor.solid.cells) v = v >= 128 ? 1 : 0;
  }
  floor.room_types = {"none"};
  if (f.has("room_types")) {
    floor.room_types.clear();
    for (const auto& t : f.array("room_types")) {
      if (!t.is_string()) f.fail("room_types", "must be an array of strings");
      floor.room_types.push_back(t.get<std::string>());
    }
    if (floor.room_types.empty()) f.fail("room_types", "must not be empty (index 0 is the unlabelled type)");
  }
  if (f.has("rooms")) {
    floor.rooms_file = f.string("rooms");
    floor.rooms = read_mask(f, "rooms", dir, floor.rooms_file);
    if (floor.rooms.rows != floor.navigable.rows || floor.rooms.cols != floor.navigable.cols)
      f.fail("rooms", "PNG '" + floor.rooms_file + "' is " + size_text(floor.rooms) + " but the navigable PNG is " +
                          size_text(floor.navigable));
    for (auto v : floor.rooms.cells)
      if (v >= floor.room_types.size())
        f.fail("rooms", "PNG '" + floor.rooms_file + "' holds room index " + std::to_string(v) + " but room_types has " +
                            std::to_string(floor.room_types.size()) + " entries");
  } else {
    floor.rooms = make_mask(floor.navigable.rows, floor.navigable.cols, 0);
  }
  return floor;
}

ObjectBox read_object(const Fields& f, const Building& b) {
  ObjectBox o;
  o.id = f.integer("id");
  o.category = f.string("category");
  if (!is_known_category(o.category)) f.fail("category", "unknown category '" + o.category + "'");
  o.floor = f.integer("floor");
  const Floor* floor = b.floor(o.floor);
  if (!floor) f.fail("floor", "floor " + std::to_string(o.floor) + " does not exist");
  const auto box = f.numbers("box_m", 4);
  o.x_min = box[0], o.y_min = box[1], o.x_max = box[2], o.y_max = box[3];
  if (!(o.x_min < o.x_max && o.y_min < o.y_max)) f.fail("box_m", "must be [xmin, ymin, xmax, ymax] with min < max");
  const double x0 = floor->grid.origin_x, y0 = floor->grid.origin_y;
  const double x1 = x0 + floor->cols() * b.resolution_m, y1 = y0 + floor->rows() * b.resolution_m;
  const double tolerance = 1e-6;
  if (o.x_min < x0 - tolerance || o.y_min < y0 - tolerance || o.x_max > x1 + tolerance || o.y_max > y1 + tolerance) {
    std::ostringstream s;
    s << "box [" << o.x_min << ", " << o.y_min << ", " << o.x_max << ", " << o.y_max << "] lies off the map of floor "
      << o.floor << " (x in [" << x0 << ", " << x1 << "], y in [" << y0 << ", " << y1 << "])";
    f.fail("box_m", s.str());
  }
  const auto z = f.numbers("z_m", 2);
  o.z_min = z[0], o.z_max = z[1];
  if (!(o.z_min < o.z_max)) f.fail("z_m", "must be [zmin, zmax] with zmin < zmax");
  return o;
}

Stair read_stair(const Fields& f, const Building& b) {
  Stair s;
  s.id = f.integer("id");
  s.lower_floor = f.integer("lower_floor");
  s.upper_floor = f.integer("upper_floor");
  if (!b.floor(s.lower_floor)) f.fail("lower_floor", "floor " + std::to_string(s.lower_floor) + " does not exist");
  if (!b.floor(s.upper_floor)) f.fail("upper_floor", "floor " + std::to_string(s.upper_floor) + " does not exist");
  if (s.lower_floor == s.upper_floor) f.fail("upper_floor", "must differ from lower_floor");
  const auto bottom = f.numbers("bottom_m", 2), top = f.numbers("top_m", 2);
  s.bottom_x = bottom[0], s.bottom_y = bottom[1], s.top_x = top[0], s.top_y = top[1];
  if (s.length() < 0.1) f.fail("top_m", "the ramp must be at least 0.1 m long");
  s.width_m = f.positive("width_m");
  return s;
}

Building parse(const std::string& path, const json& doc) {
  const Fields top(path, doc, "");
  const std::string format = top.string("format");
  if (format != kBuildingFormat) top.fail("format", "expected \"" + std::string(kBuildingFormat) + "\", got \"" + format + "\"");
  Building b;
  b.json_path = path;
  b.name = top.string("name");
  b.source = top.string_or("source", "");
  b.license = top.string_or("license", "");
  b.resolution_m = top.positive("resolution_m");
  b.wall_height_m = top.positive("wall_height_m");
  const auto dir = std::filesystem::path(path).parent_path();
  const json& floors = top.array("floors");
  if (floors.empty()) top.fail("floors", "must hold at least one floor");
  std::set<int> indices;
  for (size_t i = 0; i < floors.size(); ++i) {
    Fields f(path, floors[i], indexed("floors", i));
    Floor floor = read_floor(f, dir, b.resolution_m);
    if (!indices.insert(floor.index).second) f.fail("index", "floor index " + std::to_string(floor.index) + " appears twice");
    b.floors.push_back(std::move(floor));
  }
  std::sort(b.floors.begin(), b.floors.end(), [](const Floor& a, const Floor& c) { return a.index < c.index; });
  if (top.has("objects")) {
    const json& objects = top.array("objects");
    for (size_t i = 0; i < objects.size(); ++i) b.objects.push_back(read_object(Fields(path, objects[i], indexed("objects", i)), b));
  }
  if (top.has("stairs")) {
    const json& stairs = top.array("stairs");
    for (size_t i = 0; i < stairs.size(); ++i) b.stairs.push_back(read_stair(Fields(path, stairs[i], indexed("stairs", i)), b));
  }
  return b;
}

}  // namespace

Expected<Building, std::string> load_building(const std::string& json_path) {
  auto text = fsnav::read_file(json_path);
  if (!text) return unexpected(json_path + ": cannot read: " + text.error());
  json doc;
  try {
    doc = json::parse(text->begin(), text->end());
  } catch (const json::parse_error& e) {
    return unexpected(json_path + ": not valid JSON: " + e.what());
  }
  try {
    Building b = parse(json_path, doc);
    derive_masks(b);
    return b;
  } catch (const LoadError& e) {
    return unexpected(e.message);
  }
}

}  // namespace fsnav::building
