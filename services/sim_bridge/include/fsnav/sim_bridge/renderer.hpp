#pragma once
// Pinhole RGB-D by ray casting (DESIGN.md §5): for each horizontal direction a 2-D march
// through the floor grid collects the walls and object boxes it meets (boxes exactly, by
// slab intersection) and the stair ramps it crosses, then each pixel tests its own slope
// against that list (down a level camera's columns those tests are resolved by stretches of
// rows: src/column_segments.hpp, and 16 columns of a row at a time where they meet faces,
// the floor or the ceiling: src/row_blocks.hpp). A ramp is a sloped ground surface: on its
// lower floor it rises out of the floor (a solid wedge), on its upper floor it descends into
// an opening in the floor.
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fsnav/building/building.hpp"
#include "fsnav/building/categories.hpp"
#include "fsnav/common/image.hpp"
#include "fsnav/sim_bridge/motion.hpp"

namespace fsnav::sim_bridge {

struct CameraParams {
  int width = 640;
  int height = 480;
  double hfov_rad = 79.0 * M_PI / 180.0;
  double min_depth_m = 0.5;
  double max_depth_m = 5.0;
  double height_m = 0.88;

  double fx() const;  // square pixels: fy == fx
  double cx() const { return 0.5 * width; }
  double cy() const { return 0.5 * height; }
};

// What a pixel shows, for the ground-truth instance image (internal to the sim).
inline constexpr int32_t kPixelWall = -1;
inline constexpr int32_t kPixelFloor = -2;
inline constexpr int32_t kPixelCeiling = -3;
inline constexpr int32_t kPixelNothing = -4;  // beyond the march range
// Stair ramp k of Building::stairs shows as kPixelStairs - k (the ramp surface and its faces).
inline constexpr int32_t kPixelStairs = -16;
inline int stair_at_pixel(int32_t what) { return what <= kPixelStairs ? kPixelStairs - what : -1; }

// Whether render() shades the colour image at once, or leaves it for Renderer::colour(): the
// sim sends an image only when asked (rgb_delivery: on_request), for about a quarter of the
// steps, and the colour is most of a frame's row pass.
enum class ColourPass { Now, Deferred };

struct Frame {
  Image rgb;  // not written while colour_pending()
  std::vector<uint16_t> depth_mm;  // planar depth along the optical axis, 0 = outside [min, max]
  std::vector<float> depth_m;      // the same, unclipped (0 when nothing was hit)
  std::vector<int32_t> instance;   // object index into Building::objects, or kPixel* (stairs: stair_at_pixel)
  std::vector<Cell> seen_cells;    // floor cells crossed by the view within max depth
  int width() const { return rgb.width; }
  int height() const { return rgb.height; }
  bool colour_pending() const { return deferred.renderer != nullptr; }

  // Set by a render with ColourPass::Deferred: which render of which renderer, so that
  // Renderer::colour() shades only the frame whose rays it still holds.
  struct DeferredColour {
    const void* renderer = nullptr;
    uint64_t render = 0;
  } deferred;
};

class Renderer {
 public:
  Renderer(const building::Building& building, CameraParams camera);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Not reentrant: one renderer renders one frame at a time (it reuses its buffers).
  void render(const AgentState& agent, Frame& frame, ColourPass colour_pass = ColourPass::Now) const;
  Frame render(const AgentState& agent) const;
  // Shades the colour image of a frame whose render deferred it: the same bytes as
  // ColourPass::Now. Only for this renderer's latest render (its buffers hold that frame's
  // rays); for any other frame it returns why it cannot. Depths, instances and cells stay.
  std::optional<std::string> colour(Frame& frame) const;
  const CameraParams& camera() const { return camera_; }

 private:
  struct PixelRays;
  struct Scratch;
  const PixelRays& rays_for_tilt(double tilt) const;
  // One 2-D march per horizontal ray: the walls, boxes and ramps it meets, the cells it sees.
  void march_rays(const AgentState& agent, const building::Floor& floor, const PixelRays& rays, Frame& frame) const;
  // The row pass over the latest march: depths and instances, and the colours if asked.
  void row_pass(const AgentState& agent, Frame& frame, bool with_colour) const;

  const building::Building& building_;
  CameraParams camera_;
  std::vector<building::Rgb> object_colours_;  // by object index
  mutable std::map<long, std::unique_ptr<PixelRays>> rays_by_tilt_;  // cache, keyed by tilt in µrad
  mutable std::unique_ptr<Scratch> scratch_;
};

}  // namespace fsnav::sim_bridge
