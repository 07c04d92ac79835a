#include "fsnav/building/categories.hpp"

#include <algorithm>
#include <map>

namespace fsnav::building {

namespace {

// Room -> (category, probability that a room of this type holds one). Hand-set from the
// usual contents of houses; the figures only need to make goal search depend on rooms.
using RoomContents = std::vector<std::pair<std::string, double>>;

const std::map<std::string, RoomContents>& room_table() {
  static const std::map<std::string, RoomContents> table{
      {"bedroom",
       {{"bed", 0.95}, {"pillow", 0.8}, {"window", 0.6}, {"chest_of_drawers", 0.6}, {"cabinet", 0.3}, {"chair", 0.35}, {"cushion", 0.5},
        {"picture", 0.6}, {"plant", 0.15}, {"tv_monitor", 0.25}, {"clothes", 0.4}, {"lamp", 0.5},
        {"stool", 0.1}, {"book", 0.3}}},
      {"bathroom",
       {{"toilet", 0.95}, {"sink", 0.9}, {"towel", 0.8}, {"shower", 0.6}, {"bathtub", 0.4},
        {"cabinet", 0.4}, {"plant", 0.1}, {"picture", 0.2}, {"bottle", 0.4}}},
      {"kitchen",
       {{"oven", 0.9}, {"refrigerator", 0.9}, {"sink", 0.85}, {"counter", 0.9}, {"cabinet", 0.8},
        {"chair", 0.4}, {"stool", 0.35}, {"table", 0.4}, {"plant", 0.15}, {"bottle", 0.4}, {"cup", 0.4}}},
      {"living_room",
       {{"sofa", 0.95}, {"tv_monitor", 0.8}, {"window", 0.7}, {"chair", 0.6}, {"cushion", 0.8}, {"table", 0.7},
        {"plant", 0.55}, {"picture", 0.7}, {"fireplace", 0.3}, {"seating", 0.3}, {"lamp", 0.5},
        {"book", 0.3}, {"vase", 0.3}}},
      {"dining_room",
       {{"dining_table", 0.95}, {"chair", 0.95}, {"picture", 0.5}, {"plant", 0.35}, {"cabinet", 0.4},
        {"vase", 0.3}, {"cup", 0.2}}},
      {"hallway", {{"picture", 0.4}, {"plant", 0.25}, {"cabinet", 0.15}, {"seating", 0.1}, {"clock", 0.2}}},
      {"office",
       {{"table", 0.9}, {"chair", 0.9}, {"tv_monitor", 0.6}, {"cabinet", 0.5}, {"book", 0.6},
        {"plant", 0.3}, {"picture", 0.3}, {"sofa", 0.1}}},
      {"laundry", {{"cabinet", 0.5}, {"sink", 0.5}, {"towel", 0.5}, {"clothes", 0.7}, {"counter", 0.3}}},
      {"garage", {{"gym_equipment", 0.4}, {"cabinet", 0.5}, {"counter", 0.3}, {"stool", 0.2}}},
      {"gym", {{"gym_equipment", 0.95}, {"towel", 0.4}, {"tv_monitor", 0.3}, {"seating", 0.3}}},
  };
  return table;
}

const std::map<std::string, CategoryShape>& shape_table() {
  static const std::map<std::string, CategoryShape> table{
      {"chair", {0.5, 0.5, 0.0, 0.9, false}},
      {"bed", {1.6, 2.0, 0.0, 0.6, true}},
      {"plant", {0.4, 0.4, 0.0, 0.8, false}},
      {"toilet", {0.45, 0.7, 0.0, 0.45, true}},
      {"tv_monitor", {1.0, 0.25, 0.5, 1.2, true}},
      {"sofa", {2.0, 0.9, 0.0, 0.9, true}},
      {"table", {1.2, 0.8, 0.0, 0.75, false}},
      {"dining_table", {1.6, 0.9, 0.0, 0.75, false}},
      {"picture", {0.8, 0.06, 1.2, 1.8, true}},
      {"cabinet", {0.9, 0.5, 0.0, 1.0, true}},
      {"cushion", {0.45, 0.45, 0.0, 0.25, false}},
      {"chest_of_drawers", {1.0, 0.5, 0.0, 1.0, true}},
      {"sink", {0.6, 0.5, 0.7, 0.9, true}},
      {"stool", {0.4, 0.4, 0.0, 0.65, false}},
      {"towel", {0.6, 0.08, 0.8, 1.4, true}},
      {"shower", {0.9, 0.9, 0.0, 2.1, true}},
      {"bathtub", {1.6, 0.75, 0.0, 0.6, true}},
      {"counter", {1.8, 0.6, 0.0, 0.9, true}},
      {"fireplace", {1.4, 0.4, 0.0, 1.1, true}},
      {"gym_equipment", {1.5, 0.8, 0.0, 1.3, false}},
      {"seating", {1.2, 0.5, 0.0, 0.5, true}},
      {"clothes", {0.8, 0.4, 0.6, 1.6, true}},
      {"oven", {0.7, 0.65, 0.0, 0.9, true}},
      {"refrigerator", {0.8, 0.7, 0.0, 1.8, true}},
      {"book", {0.25, 0.2, 0.7, 0.8, false}},
      {"clock", {0.3, 0.05, 1.5, 1.8, true}},
      {"vase", {0.2, 0.2, 0.7, 1.0, false}},
      {"cup", {0.1, 0.1, 0.7, 0.8, false}},
      {"bottle", {0.1, 0.1, 0.7, 0.9, false}},
      {"lamp", {0.4, 0.4, 0.0, 1.5, false}},
      {"clutter", {0.35, 0.35, 0.0, 0.35, false}},
      {"pillow", {0.5, 0.35, 0.55, 0.75, false}},
      {"window", {1.0, 0.05, 0.9, 2.0, true}},
  };
  return table;
}

}  // namespace

const std::vector<std::string>& hm3d_categories() {
  static const std::vector<std::string> list{"chair", "bed", "plant", "toilet", "tv_monitor", "sofa"};
  return list;
}

const std::vector<std::string>& mp3d_categories() {
  static const std::vector<std::string> list{
      "chair",  "table", "picture",  "cabinet", "cushion", "sofa",    "bed",           "chest_of_drawers",
      "plant",  "sink",  "toilet",   "stool",   "towel",   "tv_monitor", "shower",     "bathtub",
      "counter", "fireplace", "gym_equipment", "seating", "clothes"};
  return list;
}

const std::vector<std::string>& known_categories() {
  static const std::vector<std::string> list = [] {
    std::vector<std::string> out;
    for (const auto& [name, shape] : shape_table()) out.push_back(name);
    return out;
  }();
  return list;
}

bool is_known_category(const std::string& category) { return shape_table().count(category) > 0; }

const std::vector<std::string>& known_room_types() {
  static const std::vector<std::string> list = [] {
    std::vector<std::string> out{"none"};
    for (const auto& [room, contents] : room_table()) out.push_back(room);
    return out;
  }();
  return list;
}

double room_affinity(const std::string& room_type, const std::string& category) {
  const auto room = room_table().find(room_type);
  if (room == room_table().end()) return 0.0;
  for (const auto& [name, p] : room->second)
    if (name == category) return p;
  return 0.0;
}

double object_cooccurrence(const std::string& a, const std::string& b) {
  // Max over rooms of the chance that both are there: "how likely one suggests the other".
  double best = 0.0;
  for (const auto& [room, contents] : room_table()) best = std::max(best, room_affinity(room, a) * room_affinity(room, b));
  return best;
}

CategoryShape category_shape(const std::string& category) {
  const auto it = shape_table().find(category);
  return it == shape_table().end() ? CategoryShape{0.5, 0.5, 0.0, 0.8, false} : it->second;
}

namespace {
// FNV-1a: a stable hash so that colours do not depend on table order.
unsigned hash_name(const std::string& name) {
  unsigned h = 2166136261u;
  for (unsigned char c : name) h = (h ^ c) * 16777619u;
  return h;
}
Rgb colour_from_hash(unsigned h, int lo, int span) {
  return Rgb{static_cast<unsigned char>(lo + (h & 0xff) % span), static_cast<unsigned char>(lo + ((h >> 8) & 0xff) % span),
             static_cast<unsigned char>(lo + ((h >> 16) & 0xff) % span)};
}
}  // namespace

Rgb category_colour(const std::string& category) { return colour_from_hash(hash_name(category), 40, 200); }

Rgb room_colour(const std::string& room_type) { return colour_from_hash(hash_name(room_type) * 2654435761u, 150, 90); }

}  // namespace fsnav::building
