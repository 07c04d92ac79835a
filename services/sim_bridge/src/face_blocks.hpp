#pragma once
// The renderer's row pass for faces of a level camera: down a level column a Fixed segment
// (column_segments.hpp) meets one wall or box face at one distance, so every pixel of it has
// the same depth, instance, fog, base colour, shade and texture column; only the height where
// the ray meets the face (eye + m·s) changes from row to row, and with it the texture row and
// the skirting. The segment's constants are taken once per column when its segment begins
// (FaceColumns::set); a block of kShadeBlock columns of a row that all lie in such segments is
// then coloured and its depths written in one pass of fixed-count loops (shade_face_block),
// with no surface fields written and read back. The same float and double expressions as the
// per-pixel pass and shade_block, in the same order, so the same bytes. Private to the sim.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fsnav/building/building.hpp"
#include "shading.hpp"

namespace fsnav::sim_bridge::shading {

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
  std::vector<uint8_t> red, green, blue;
  std::vector<uint8_t> is_face;     // 1 while the column's current segment is such a face
  std::vector<int32_t> non_faces;  // by block: how many of its columns are not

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
  void clear(int i);  // column i is not in a face segment
  bool block_is_faces(int first_column) const { return non_faces[static_cast<size_t>(first_column / kShadeBlock)] == 0; }
};

// The kShadeBlock pixels of a row from column `first_column`, all in face segments: `slope`
// is the row's slopes from that column, `eye` the eye's height above the floor; writes their
// RGB (3 bytes a pixel), depth_m, depth_mm and instance from the given pointers on.
void shade_face_block(const FaceColumns& columns, size_t first_column, const float* slope, float eye, uint8_t* rgb, float* depth_m,
                      uint16_t* depth_mm, int32_t* instance);

}  // namespace fsnav::sim_bridge::shading
