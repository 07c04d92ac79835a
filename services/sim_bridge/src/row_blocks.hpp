#pragma once
// The renderer's row pass in blocks of kShadeBlock columns whose pixels are found and shaded
// alike, from constants taken once per column when its segment (column_segments.hpp) begins,
// with no surface fields written and read back (shade_block's RowSurfaces):
// - a face block: every column in a Fixed segment of a level column, one wall or box face at
//   one distance, so every pixel of the segment has the same depth, instance, fog, base
//   colour, shade and texture column; only the height where the ray meets the face
//   (eye + m·s) changes from row to row, and with it the texture row and the skirting;
// - a plane block: every column in a Floor or Ceiling segment, whose pixels meet the plane
//   at eye/−m or (wall_h − eye)/m along the segment's one ray.
// The same float and double expressions as the pixel pass and shade_block, in the same order,
// so the same bytes (built with -ffp-contract=off: see CMakeLists.txt). Private to the sim.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "column_segments.hpp"
#include "fsnav/building/building.hpp"
#include "shading.hpp"

namespace fsnav::sim_bridge::shading {

// Which kind of block a column can be part of on the current row, with the count of each
// kind per block.
class BlockKinds {
 public:
  enum Kind : uint8_t { Other, Face, Plane };
  void resize(int width);
  void set(int column, Kind kind);
  bool all(int first_column, Kind kind) const {
    return count_[static_cast<size_t>(first_column / kShadeBlock) * 3 + kind] == kShadeBlock;
  }

 private:
  std::vector<Kind> kind_;
  std::vector<int32_t> count_;  // by block and kind
};

// What a face segment gives all its pixels, column by column (arrays padded to whole blocks).
struct FaceColumns {
  std::vector<float> s;               // horizontal distance to the face
  std::vector<float> face_shade;      // by face: walls 0.95 / 0.8, boxes 0.85 / 0.7
  std::vector<float> skirting_below;  // walls 0.08 m (darker below), boxes −∞ (none)
  std::vector<double> v_scale;        // the texture's v per metre of height: walls 1, boxes 2
  std::vector<int32_t> cell_u;        // texture cell along the face
  std::vector<float> fog, depth_m;
  std::vector<uint16_t> depth_mm;
  std::vector<int32_t> instance;
  std::vector<float> red, green, blue;  // the base colour (rgb_words)

  void resize(int width);
  // Column i is in a face segment: distance s, texture coordinate u along the face (already
  // scaled as the pixel pass scales it), and the rest as above.
  struct Face {
    float s;
    double u;
    double v_scale;
    float face_shade, skirting_below;
    float fog, depth_m;
    uint16_t depth_mm;
    int32_t instance;
    building::Rgb colour;
  };
  void set(int i, const Face& face);
};

// The kShadeBlock pixels of a row from column `first_column`, all in face segments: `slope`
// is the row's slopes from that column, `eye` the eye's height above the floor; writes their
// RGB (3 bytes a pixel), depth_m, depth_mm and instance from the given pointers on.
void shade_face_block(const FaceColumns& columns, size_t first_column, const float* slope, float eye, uint8_t* rgb, float* depth_m,
                      uint16_t* depth_mm, int32_t* instance);
// Only the depths and instances of those pixels, for a frame whose colour waits (no texture).
void face_block_depths(const FaceColumns& columns, size_t first_column, float* depth_m, uint16_t* depth_mm, int32_t* instance);

// A Floor or Ceiling segment's ray, column by column.
struct PlaneColumns {
  std::vector<int32_t> floor;  // 1 floor, 0 ceiling
  std::vector<double> dx, dy;  // the ray's horizontal direction

  void resize(int width);
  void set(int i, bool is_floor, double ray_dx, double ray_dy);
};

// What a plane block needs of the frame: the camera, the agent, the floor's grid and rooms.
struct PlaneFrame {
  float eye, wall_h, min_depth, max_depth;
  double reach;
  double agent_x, agent_y;
  double origin_x, origin_y, resolution;  // the floor's grid
  const building::Mask* rooms;
  const building::Rgb* room_colours;  // by room index; the last for indices beyond
  size_t room_colour_count;
};

// As shade_face_block, for kShadeBlock columns all in Floor or Ceiling segments;
// `inv_horizontal` is the row's 1/|horizontal part| from that column.
void shade_plane_block(const PlaneColumns& columns, size_t first_column, const PlaneFrame& frame, const float* slope,
                       const float* inv_horizontal, uint8_t* rgb, float* depth_m, uint16_t* depth_mm, int32_t* instance);
// Only the depths and instances of those pixels (no hit point, room or texture).
void plane_block_depths(const PlaneColumns& columns, size_t first_column, const PlaneFrame& frame, const float* slope,
                        const float* inv_horizontal, float* depth_m, uint16_t* depth_mm, int32_t* instance);

// Column by column, the segment of the current row and what it gives the row blocks.
struct RowBlocks {
  BlockKinds kinds;
  FaceColumns faces;
  PlaneColumns planes;
  // The columns whose segment begins on each row (a counting sort of the segments' first
  // rows): the rows visit only those, not every column's segment.
  std::vector<int32_t> first_of_row, starting, next;

  // For a frame of `width` × `height` pixels with these segments.
  void start(const raycast::ColumnSegments& segments, int width, int height);
  // Column i's segment begins on this row; `ray` is the segment's. A face block needs a
  // Fixed segment of a level column (one depth) whose hit is a wall's or a box's face within
  // `reach`; a plane block a Floor or Ceiling segment.
  void take(int i, const raycast::Segment& segment, const raycast::RayHits& ray, double reach,
            const std::vector<building::Rgb>& object_colours);
};

}  // namespace fsnav::sim_bridge::shading
