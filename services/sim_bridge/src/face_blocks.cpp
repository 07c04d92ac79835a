#include "face_blocks.hpp"

#include <cstring>

namespace fsnav::sim_bridge::shading {

void FaceColumns::resize(int width) {
  const size_t n = static_cast<size_t>((width + kShadeBlock - 1) / kShadeBlock * kShadeBlock);
  for (auto* f : {&s, &face_shade, &skirting_below, &fog, &depth_m}) f->assign(n, 0.0f);
  v_scale.assign(n, 0.0);
  cell_u.assign(n, 0);
  depth_mm.assign(n, 0);
  instance.assign(n, 0);
  for (auto* f : {&red, &green, &blue}) f->assign(n, 0);
  is_face.assign(n, 0);
  non_faces.assign(n / kShadeBlock, kShadeBlock);
}

void FaceColumns::set(int i, const Face& face) {
  const size_t k = static_cast<size_t>(i);
  s[k] = face.s, face_shade[k] = face.face_shade, skirting_below[k] = face.skirting_below, v_scale[k] = face.v_scale;
  cell_u[k] = texture_cell(face.u);
  fog[k] = face.fog, depth_m[k] = face.depth_m, depth_mm[k] = face.depth_mm, instance[k] = face.instance;
  red[k] = face.colour.r, green[k] = face.colour.g, blue[k] = face.colour.b;
  if (!is_face[k]) is_face[k] = 1, --non_faces[k / kShadeBlock];
}

void FaceColumns::clear(int i) {
  const size_t k = static_cast<size_t>(i);
  if (is_face[k]) is_face[k] = 0, ++non_faces[k / kShadeBlock];
}

// As the pixel pass and shade_block for these pixels: pz = eye + m·s; v = pz·v_scale (the
// pass's (double)pz for walls, pz·2.0 for boxes: ×1.0 is exact); the shade, face × skirting
// (a box's ×1.0 is exact); textured; factor = shade · light · fog.
FSNAV_SHADE_BLOCK_CLONES void shade_face_block(const FaceColumns& columns, size_t first_column, const float* slope, float eye,
                                               uint8_t* rgb, float* depth_m, uint16_t* depth_mm, int32_t* instance) {
  constexpr int n = kShadeBlock;
  const size_t c = first_column;
  const float* s = columns.s.data() + c;
  const float* face_shade = columns.face_shade.data() + c;
  const float* skirting_below = columns.skirting_below.data() + c;
  const double* v_scale = columns.v_scale.data() + c;
  const int32_t* cell_u = columns.cell_u.data() + c;
  const float* fog = columns.fog.data() + c;
  float pz[n], factor[n];
  int32_t cell_v[n];
  for (int i = 0; i < n; ++i) pz[i] = eye + slope[i] * s[i];
  for (int i = 0; i < n; ++i) cell_v[i] = texture_cell_of_scaled(static_cast<double>(pz[i]) * v_scale[i] * 50);
  for (int i = 0; i < n; ++i) {
    const float shade = face_shade[i] * (pz[i] < skirting_below[i] ? 0.55f : 1.0f);
    factor[i] = shade * brightness(hash2(cell_u[i], cell_v[i])) * fog[i];
  }
  uint32_t words[n];
  rgb_words(columns.red.data() + c, columns.green.data() + c, columns.blue.data() + c, factor, words);
  store_rgb_words(words, n, rgb);
  std::memcpy(depth_m, columns.depth_m.data() + c, n * sizeof(float));
  std::memcpy(depth_mm, columns.depth_mm.data() + c, n * sizeof(uint16_t));
  std::memcpy(instance, columns.instance.data() + c, n * sizeof(int32_t));
}

}  // namespace fsnav::sim_bridge::shading
