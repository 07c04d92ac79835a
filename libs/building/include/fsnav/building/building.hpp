#pragma once
// A building in the `fsnav-building/1` format (DESIGN.md §5): floors with navigable,
// solid and room masks, object boxes and stair ramps, loaded from one JSON document.
#include <cstdint>
#include <string>
#include <vector>

#include "fsnav/common/expected.hpp"
#include "fsnav/common/geometry.hpp"

namespace fsnav::building {

inline constexpr const char* kBuildingFormat = "fsnav-building/1";

// A row-major 8-bit mask of one floor (row r = y, column c = x).
struct Mask {
  int rows = 0;
  int cols = 0;
  std::vector<uint8_t> cells;

  bool inside(int r, int c) const { return r >= 0 && c >= 0 && r < rows && c < cols; }
  uint8_t at(int r, int c) const { return cells[static_cast<size_t>(r) * cols + c]; }
  uint8_t& at(int r, int c) { return cells[static_cast<size_t>(r) * cols + c]; }
  // Outside the map reads as 0.
  uint8_t get(int r, int c) const { return inside(r, c) ? at(r, c) : 0; }
};

Mask make_mask(int rows, int cols, uint8_t value = 0);

struct ObjectBox {
  int id = 0;
  std::string category;
  int floor = 0;
  double x_min = 0, y_min = 0, x_max = 0, y_max = 0;
  double z_min = 0, z_max = 0;  // above the floor's elevation

  double centre_x() const { return 0.5 * (x_min + x_max); }
  double centre_y() const { return 0.5 * (y_min + y_max); }
  // Distance from a point to the footprint (0 inside).
  double distance_to(double x, double y) const;
};

struct Stair {
  int id = 0;
  int lower_floor = 0;
  int upper_floor = 0;
  double bottom_x = 0, bottom_y = 0;
  double top_x = 0, top_y = 0;
  double width_m = 1.0;

  // Position along the ramp (0 at bottom, 1 at top) and signed lateral offset.
  double along(double x, double y) const;
  double lateral(double x, double y) const;
  bool contains(double x, double y) const;
  double length() const;
};

struct Floor {
  int index = 0;
  double elevation_m = 0;
  GridTransform grid;
  Mask navigable;  // 1 = the robot's centre may stand here
  Mask solid;      // 1 = wall or fixed geometry (derived when the file has none)
  Mask rooms;      // index into room_types, 0 = unlabelled (all 0 without a rooms file)
  std::vector<std::string> room_types;
  // Derived: for each cell the objects (indices into Building::objects) whose box covers
  // it; boxes may overlap (a cup on a table), so a cell refers to a shared list.
  std::vector<int32_t> object_slot;             // per cell, -1 = no object
  std::vector<std::vector<int>> slot_objects;  // the lists object_slot points at
  std::string navigable_file, solid_file, rooms_file;  // as named in the JSON (written back as is)

  int rows() const { return navigable.rows; }
  int cols() const { return navigable.cols; }
  bool navigable_at(double x, double y) const;
  bool has_object(int r, int c) const {
    return navigable.inside(r, c) && object_slot[static_cast<size_t>(r) * cols() + c] >= 0;
  }
  // Objects covering a cell (empty when none or outside the map).
  const std::vector<int>& objects_at(int r, int c) const;
  std::string room_at(const Cell& cell) const;
};

struct Building {
  std::string name;
  std::string source;
  std::string license;
  double resolution_m = 0.05;
  double wall_height_m = 2.5;
  std::vector<Floor> floors;  // sorted by index
  std::vector<ObjectBox> objects;
  std::vector<Stair> stairs;
  std::string json_path;  // where it was loaded from (empty for a generated building)

  const Floor* floor(int index) const;
  Floor* floor(int index);
  // Objects of a category, as indices into `objects`.
  std::vector<size_t> instances_of(const std::string& category) const;
};

// Loads and validates a building; the error names the file, the field and the problem.
Expected<Building, std::string> load_building(const std::string& json_path);

// Writes `<dir>/<name>.json` and its PNGs (file names <name>.f<i>.{nav,solid,rooms}.png);
// returns the JSON path or an error naming the file that could not be written.
Expected<std::string, std::string> write_building(const Building& building, const std::string& dir);

// Fills Floor::object_slot from the boxes and, for a floor whose solid mask is empty (no
// solid file), the solid mask by the contract's rule: every cell that is neither navigable
// nor inside an object box. The loader and the generator both call it.
void derive_masks(Building& building);

}  // namespace fsnav::building
