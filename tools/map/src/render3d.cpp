// fsnav-map --3d: the perspective view of an episode's OcTree (render3d.hpp).
#include "fsnav/map/render3d.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <opencv2/imgproc.hpp>

#include "fsnav/map/render.hpp"

namespace fsnav::map {

namespace {

using voxel_map::Point3;

Point3 minus(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
double dot(const Point3& a, const Point3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Point3 cross(const Point3& a, const Point3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Point3 unit(const Point3& a) {
  const double n = std::sqrt(dot(a, a));
  return {a.x / n, a.y / n, a.z / n};
}

// A pinhole camera looking at the scene's centre; project() gives image-plane coordinates
// before they are fitted to the picture.
struct ViewCamera {
  Point3 eye, forward, right, up;

  ViewCamera(const Point3& centre, double radius, const Render3dOptions& o) {
    const double a = o.azimuth_deg * M_PI / 180, e = o.elevation_deg * M_PI / 180, distance = 2.2 * radius;
    eye = {centre.x + distance * std::cos(e) * std::cos(a), centre.y + distance * std::cos(e) * std::sin(a),
           centre.z + distance * std::sin(e)};
    forward = unit(minus(centre, eye));
    right = unit(cross(forward, Point3{0, 0, 1}));
    up = cross(right, forward);
  }
  double depth(const Point3& p) const { return dot(minus(p, eye), forward); }
  cv::Point2d project(const Point3& p) const {
    const Point3 v = minus(p, eye);
    const double z = std::max(dot(v, forward), 1e-3);
    return {dot(v, right) / z, -dot(v, up) / z};
  }
};

// Height in [0, 1] to blue → cyan → green → yellow → red (RGB).
cv::Scalar height_colour(double t, double shade) {
  t = std::clamp(t, 0.0, 1.0);
  const double r = std::clamp(1.5 - std::abs(4 * t - 3), 0.0, 1.0), g = std::clamp(1.5 - std::abs(4 * t - 2), 0.0, 1.0),
               b = std::clamp(1.5 - std::abs(4 * t - 1), 0.0, 1.0);
  return cv::Scalar(255 * r * shade, 255 * g * shade, 255 * b * shade);
}

// The occupied voxels drawn: those at most `ceiling_cut_m` above the floor they stand on.
std::vector<voxel_map::Voxel> kept_voxels(const voxel_map::VoxelMap& map, std::vector<std::pair<int, double>> floors,
                                          double ceiling_cut_m) {
  std::vector<voxel_map::Voxel> voxels = map.occupied_voxels();
  if (floors.empty() && !voxels.empty()) {
    double lowest = voxels.front().centre.z;
    for (const auto& v : voxels) lowest = std::min(lowest, v.centre.z);
    floors.push_back({0, lowest});
  }
  std::vector<voxel_map::Voxel> out;
  for (const auto& v : voxels) {
    double floor = floors.front().second;
    for (const auto& [index, height] : floors)
      if (height <= v.centre.z + 0.3) floor = height;  // the floor slab's own voxels count as that floor's
    if (v.centre.z - floor <= ceiling_cut_m) out.push_back(v);
  }
  return out;
}

// The cube's faces that face the eye, as corner lists, top face first.
std::vector<std::array<Point3, 4>> visible_faces(const voxel_map::Voxel& v, const Point3& eye) {
  const double h = v.size_m / 2;
  const Point3& c = v.centre;
  std::vector<std::array<Point3, 4>> faces;
  if (eye.z > c.z + h)
    faces.push_back({{{c.x - h, c.y - h, c.z + h}, {c.x + h, c.y - h, c.z + h}, {c.x + h, c.y + h, c.z + h},
                      {c.x - h, c.y + h, c.z + h}}});
  const double sx = eye.x > c.x ? h : -h, sy = eye.y > c.y ? h : -h;
  faces.push_back({{{c.x + sx, c.y - h, c.z - h}, {c.x + sx, c.y + h, c.z - h}, {c.x + sx, c.y + h, c.z + h},
                    {c.x + sx, c.y - h, c.z + h}}});
  faces.push_back({{{c.x - h, c.y + sy, c.z - h}, {c.x + h, c.y + sy, c.z - h}, {c.x + h, c.y + sy, c.z + h},
                    {c.x - h, c.y + sy, c.z + h}}});
  return faces;
}

}  // namespace

std::vector<std::pair<int, double>> floor_heights(const std::vector<episode_log::LoggedPose>& trajectory) {
  std::map<int, std::vector<double>> heights;
  for (const auto& p : trajectory) heights[p.floor].push_back(p.z);
  std::vector<std::pair<int, double>> out;
  for (auto& [floor, zs] : heights) {
    std::nth_element(zs.begin(), zs.begin() + static_cast<std::ptrdiff_t>(zs.size() / 2), zs.end());
    out.push_back({floor, zs[zs.size() / 2]});
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  return out;
}

Expected<Image, std::string> render_map3d(const voxel_map::VoxelMap& map,
                                          const std::vector<episode_log::LoggedPose>& trajectory,
                                          const Render3dOptions& o) {
  std::vector<voxel_map::Voxel> voxels = kept_voxels(map, floor_heights(trajectory), o.ceiling_cut_m);
  if (voxels.empty()) return unexpected(std::string("the 3-D map has no occupied voxel to draw"));
  Point3 lo = voxels.front().centre, hi = lo;
  for (const auto& v : voxels) {
    lo = {std::min(lo.x, v.centre.x), std::min(lo.y, v.centre.y), std::min(lo.z, v.centre.z)};
    hi = {std::max(hi.x, v.centre.x), std::max(hi.y, v.centre.y), std::max(hi.z, v.centre.z)};
  }
  const Point3 centre{(lo.x + hi.x) / 2, (lo.y + hi.y) / 2, (lo.z + hi.z) / 2};
  const ViewCamera camera(centre, std::max(0.5 * std::sqrt(dot(minus(hi, lo), minus(hi, lo))), 1.0), o);

  // Fit the projected scene into the picture below a title strip.
  const int title = 28, margin = 16;
  cv::Point2d pmin(1e9, 1e9), pmax(-1e9, -1e9);
  for (const auto& v : voxels) {
    const cv::Point2d p = camera.project(v.centre);
    pmin = {std::min(pmin.x, p.x), std::min(pmin.y, p.y)};
    pmax = {std::max(pmax.x, p.x), std::max(pmax.y, p.y)};
  }
  const double scale = std::min((o.width - 2 * margin) / std::max(pmax.x - pmin.x, 1e-6),
                                (o.height - title - 2 * margin) / std::max(pmax.y - pmin.y, 1e-6));
  auto pixel = [&](const Point3& p) {
    const cv::Point2d q = camera.project(p);
    return cv::Point(static_cast<int>(std::lround(margin + (q.x - pmin.x) * scale)),
                     static_cast<int>(std::lround(title + margin + (q.y - pmin.y) * scale)));
  };

  Image image = make_image(o.width, o.height, 3);
  cv::Mat canvas(o.height, o.width, CV_8UC3, image.pixels.data());
  canvas.setTo(cv::Scalar(245, 245, 245));
  std::sort(voxels.begin(), voxels.end(), [&](const auto& a, const auto& b) {
    return camera.depth(a.centre) > camera.depth(b.centre);  // painter's order: far first
  });
  const double span = std::max(hi.z - lo.z, 1e-6);
  for (const auto& v : voxels) {
    const double t = (v.centre.z - lo.z) / span;
    double shade = 1.0;
    for (const auto& face : visible_faces(v, camera.eye)) {
      std::array<cv::Point, 4> corners;
      for (size_t i = 0; i < 4; ++i) corners[i] = pixel(face[i]);
      cv::fillConvexPoly(canvas, corners.data(), 4, height_colour(t, shade), cv::LINE_8);
      shade -= 0.2;  // the sides darker than the top
    }
  }
  std::vector<cv::Point> path;
  for (const auto& p : trajectory) path.push_back(pixel(Point3{p.x, p.y, p.z + 0.3}));
  const cv::Scalar trajectory_colour(kTrajectoryColour[0], kTrajectoryColour[1], kTrajectoryColour[2]);
  if (!path.empty()) {
    cv::polylines(canvas, path, false, trajectory_colour, 2, cv::LINE_AA);
    cv::circle(canvas, path.front(), 6, cv::Scalar(0, 170, 0), cv::FILLED, cv::LINE_AA);
    cv::circle(canvas, path.back(), 6, cv::Scalar(220, 0, 0), cv::FILLED, cv::LINE_AA);
  }
  const std::string caption = o.title + (o.title.empty() ? "" : ": ") + std::to_string(voxels.size()) +
                              " occupied voxels at " + std::to_string(static_cast<int>(map.resolution_m() * 100)) +
                              " cm, ceilings cut above " + std::to_string(o.ceiling_cut_m).substr(0, 3) + " m";
  cv::putText(canvas, caption, cv::Point(margin, 20), cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  return image;
}

}  // namespace fsnav::map
