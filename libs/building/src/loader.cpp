// Loader of `fsnav-building/1` files, over the shared field reader (libs/json_fields).
// Every rejection names the file, the field (as a JSON path such as objects[3].box_m) and
// the problem.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "fsnav/building/building.hpp"
#include "fsnav/building/categories.hpp"
#include "fsnav/common/image.hpp"
#include "fsnav/json_fields/json_fields.hpp"

namespace fsnav::building {

namespace {

using nlohmann::json;

using json_fields::Field;
using json_fields::FieldError;

// The PNG a field names, in the building's folder.
Mask read_mask(const Field& name, const std::filesystem::path& dir) {
  const std::string png_path = (dir / name.text()).string();
  auto bytes = fsnav::read_file(png_path);
  if (!bytes) name.fail("names PNG '" + png_path + "', which cannot be read: " + bytes.error());
  auto image = decode_image(*bytes);
  if (!image) name.fail("names PNG '" + png_path + "', which does not decode: " + image.error());
  if (image->channels != 1) name.fail("names PNG '" + png_path + "', which must be 8-bit grey but has " + std::to_string(image->channels) +
              " channels");
  Mask mask;
  mask.rows = image->height;
  mask.cols = image->width;
  mask.cells = std::move(image->pixels);
  return mask;
}

std::string size_text(const Mask& m) { return std::to_string(m.cols) + "x" + std::to_string(m.rows); }

Floor read_floor(const Field& f, const std::filesystem::path& dir, double resolution) {
  Floor floor;
  floor.index = f["index"].integer();
  floor.elevation_m = f["elevation_m"].number();
  const auto origin = f["origin_m"].numbers(2, "[x, y]");
  floor.grid = GridTransform{origin[0], origin[1], resolution};
  const Field navigable = f["navigable"];
  floor.navigable_file = navigable.text();
  floor.navigable = read_mask(navigable, dir);
  if (floor.navigable.rows == 0 || floor.navigable.cols == 0) navigable.fail("names an empty PNG");
  for (auto& v : floor.navigable.cells) {
    if (v != 0 && v != 255) navigable.fail("names PNG '" + floor.navigable_file + "', which must hold only 0 and 255, found " +
                     std::to_string(v));
    v = v ? 1 : 0;
  }
  if (const auto solid = f.optional("solid")) {
    floor.solid_file = solid->text();
    floor.solid = read_mask(*solid, dir);
    if (floor.solid.rows != floor.navigable.rows || floor.solid.cols != floor.navigable.cols)
      solid->fail("names PNG '" + floor.solid_file + "', which is " + size_text(floor.solid) + " but the navigable PNG is " +
                  size_text(floor.navigable));
    for (auto& v : floor.solid.cells) v = v >= 128 ? 1 : 0;
  }
  floor.room_types = {"none"};
  if (const auto room_types = f.optional("room_types")) {
    floor.room_types.clear();
    for (const Field& t : room_types->items()) floor.room_types.push_back(t.text());
    if (floor.room_types.empty()) room_types->fail("must not be empty (index 0 is the unlabelled type)");
  }
  if (const auto rooms = f.optional("rooms")) {
    floor.rooms_file = rooms->text();
    floor.rooms = read_mask(*rooms, dir);
    if (floor.rooms.rows != floor.navigable.rows || floor.rooms.cols != floor.navigable.cols)
      rooms->fail("names PNG '" + floor.rooms_file + "', which is " + size_text(floor.rooms) + " but the navigable PNG is " +
                  size_text(floor.navigable));
    for (auto v : floor.rooms.cells)
      if (v >= floor.room_types.size())
        rooms->fail("names PNG '" + floor.rooms_file + "', which holds room index " + std::to_string(v) + " but room_types has " +
                    std::to_string(floor.room_types.size()) + " entries");
  } else {
    floor.rooms = make_mask(floor.navigable.rows, floor.navigable.cols, 0);
  }
  return floor;
}

ObjectBox read_object(const Field& f, const Building& b) {
  ObjectBox o;
  o.id = f["id"].integer();
  o.category = f["category"].text();
  if (!is_known_category(o.category)) f["category"].fail("names an unknown category '" + o.category + "'");
  o.floor = f["floor"].integer();
  const Floor* floor = b.floor(o.floor);
  if (!floor) f["floor"].fail("names floor " + std::to_string(o.floor) + ", which does not exist");
  const Field box_field = f["box_m"];
  const auto box = box_field.numbers(4, "[xmin, ymin, xmax, ymax]");
  o.x_min = box[0], o.y_min = box[1], o.x_max = box[2], o.y_max = box[3];
  if (!(o.x_min < o.x_max && o.y_min < o.y_max)) box_field.fail("must be [xmin, ymin, xmax, ymax] with min < max");
  const double x0 = floor->grid.origin_x, y0 = floor->grid.origin_y;
  const double x1 = x0 + floor->cols() * b.resolution_m, y1 = y0 + floor->rows() * b.resolution_m;
  const double tolerance = 1e-6;
  if (o.x_min < x0 - tolerance || o.y_min < y0 - tolerance || o.x_max > x1 + tolerance || o.y_max > y1 + tolerance) {
    std::ostringstream s;
    s << "holds box [" << o.x_min << ", " << o.y_min << ", " << o.x_max << ", " << o.y_max << "], which lies off the map of floor "
      << o.floor << " (x in [" << x0 << ", " << x1 << "], y in [" << y0 << ", " << y1 << "])";
    box_field.fail(s.str());
  }
  const Field z_field = f["z_m"];
  const auto z = z_field.numbers(2, "[zmin, zmax]");
  o.z_min = z[0], o.z_max = z[1];
  if (!(o.z_min < o.z_max)) z_field.fail("must be [zmin, zmax] with zmin < zmax");
  return o;
}

Stair read_stair(const Field& f, const Building& b) {
  Stair s;
  s.id = f["id"].integer();
  s.lower_floor = f["lower_floor"].integer();
  s.upper_floor = f["upper_floor"].integer();
  if (!b.floor(s.lower_floor)) f["lower_floor"].fail("names floor " + std::to_string(s.lower_floor) + ", which does not exist");
  if (!b.floor(s.upper_floor)) f["upper_floor"].fail("names floor " + std::to_string(s.upper_floor) + ", which does not exist");
  if (s.lower_floor == s.upper_floor) f["upper_floor"].fail("must differ from lower_floor");
  const auto bottom = f["bottom_m"].numbers(2, "[x, y]"), top = f["top_m"].numbers(2, "[x, y]");
  s.bottom_x = bottom[0], s.bottom_y = bottom[1], s.top_x = top[0], s.top_y = top[1];
  if (s.length() < 0.1) f["top_m"].fail("must lie at least 0.1 m from bottom_m (the ramp's length)");
  s.width_m = f["width_m"].positive();
  return s;
}

Building parse(const std::string& path, const json& doc) {
  const Field top(doc, path);
  top["format"].one_of({kBuildingFormat});
  Building b;
  b.json_path = path;
  b.name = top["name"].text();
  if (const auto source = top.optional("source")) b.source = source->text();
  if (const auto license = top.optional("license")) b.license = license->text();
  b.resolution_m = top["resolution_m"].positive();
  b.wall_height_m = top["wall_height_m"].positive();
  const auto dir = std::filesystem::path(path).parent_path();
  const Field floors = top["floors"];
  if (floors.items().empty()) floors.fail("must hold at least one floor");
  std::set<int> indices;
  for (const Field& f : floors.items()) {
    Floor floor = read_floor(f, dir, b.resolution_m);
    if (!indices.insert(floor.index).second) f["index"].fail("repeats floor index " + std::to_string(floor.index));
    b.floors.push_back(std::move(floor));
  }
  std::sort(b.floors.begin(), b.floors.end(), [](const Floor& a, const Floor& c) { return a.index < c.index; });
  if (const auto objects = top.optional("objects"))
    for (const Field& o : objects->items()) b.objects.push_back(read_object(o, b));
  if (const auto stairs = top.optional("stairs"))
    for (const Field& s : stairs->items()) b.stairs.push_back(read_stair(s, b));
  return b;
}

}  // namespace

Expected<Building, std::string> load_building(const std::string& json_path) {
  auto text = fsnav::read_file(json_path);
  if (!text) return unexpected(json_path + ": cannot read: " + text.error());
  try {
    const json doc = json_fields::parse_object(std::string(text->begin(), text->end()), json_path, "a building");
    Building b = parse(json_path, doc);
    derive_masks(b);
    return b;
  } catch (const FieldError& e) {
    return unexpected(std::string(e.what()));
  }
}

}  // namespace fsnav::building
