#pragma once
// The object categories and room types the sim knows, and the room–object co-occurrence
// table shared by the procedural generator (where to put things) and the simulated
// perception (image–text score, room affinity). One table, so that what the generator
// makes likely is what the perception models "know".
#include <string>
#include <vector>

namespace fsnav::building {

// HM3D ObjectNav's six goal categories.
const std::vector<std::string>& hm3d_categories();
// MP3D ObjectNav's 21 goal categories.
const std::vector<std::string>& mp3d_categories();
// Every category a building file may use: the two goal sets, the Gibson context classes
// and the generator's furniture and clutter.
const std::vector<std::string>& known_categories();
bool is_known_category(const std::string& category);

// Room types of the generator (index 0 of a building's room_types is "none").
const std::vector<std::string>& known_room_types();

// P(an instance of `category` is in a room of `room_type`) in [0, 1]; 0 for unknown pairs.
double room_affinity(const std::string& room_type, const std::string& category);
// How often two categories share a room, in [0, 1] (from the room table).
double object_cooccurrence(const std::string& a, const std::string& b);

// Typical size of an instance: footprint (width, depth) and height span, in metres.
struct CategoryShape {
  double width_m;
  double depth_m;
  double z_min_m;
  double z_max_m;
  bool against_wall;  // placed along a wall rather than free-standing
};
CategoryShape category_shape(const std::string& category);

// A stable colour per category, per room type (RGB).
struct Rgb {
  unsigned char r, g, b;
};
Rgb category_colour(const std::string& category);
Rgb room_colour(const std::string& room_type);

}  // namespace fsnav::building
