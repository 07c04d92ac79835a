#include "fsnav/sim/cli.hpp"

#include <cstdio>
#include <iostream>
#include <sstream>

#include "fsnav/building/building.hpp"
#include "fsnav/common/image.hpp"
#include "fsnav/sim/episodes.hpp"
#include "fsnav/sim/motion.hpp"
#include "fsnav/sim/navigation.hpp"
#include "fsnav/sim/renderer.hpp"

namespace fsnav::sim {

namespace {

std::optional<std::string> value_after(const std::vector<std::string>& args, const std::string& flag) {
  for (size_t i = 0; i + 1 < args.size(); ++i)
    if (args[i] == flag) return args[i + 1];
  return std::nullopt;
}

bool has_flag(const std::vector<std::string>& args, const std::string& flag) {
  for (const auto& a : args)
    if (a == flag) return true;
  return false;
}

int check(const std::string& path) {
  auto b = building::load_building(path);
  if (!b) {
    std::cerr << b.error() << "\n";
    return 1;
  }
  size_t navigable = 0;
  for (const auto& f : b->floors)
    for (auto v : f.navigable.cells) navigable += v;
  std::cout << path << ": ok: " << b->name << ", " << b->floors.size() << " floor(s), " << b->objects.size() << " objects, "
            << b->stairs.size() << " stairs, navigable " << navigable * b->resolution_m * b->resolution_m << " m2\n";
  return 0;
}

// "x,y,yaw" with yaw in radians.
bool parse_pose(const std::string& text, double& x, double& y, double& yaw) {
  char c1 = 0, c2 = 0;
  std::istringstream in(text);
  return (in >> x >> c1 >> y >> c2 >> yaw) && c1 == ',' && c2 == ',' && in.peek() == EOF;
}

int render(const std::vector<std::string>& args) {
  const auto path = value_after(args, "--render"), out = value_after(args, "--out"), pose = value_after(args, "--pose");
  if (!path || !out || !pose) {
    std::cerr << "usage: sim_bridge --render FILE.json --floor F --pose x,y,yaw --out frame.png [--size WxH] [--tilt RAD]\n";
    return 2;
  }
  auto b = building::load_building(*path);
  if (!b) {
    std::cerr << b.error() << "\n";
    return 1;
  }
  AgentState agent;
  double x = 0, y = 0, yaw = 0;
  if (!parse_pose(*pose, x, y, yaw)) {
    std::cerr << "--pose '" << *pose << "': expected x,y,yaw (metres, metres, radians)\n";
    return 2;
  }
  int floor = 0;
  try {
    floor = std::stoi(value_after(args, "--floor").value_or("0"));
  } catch (const std::exception&) {
    std::cerr << "--floor: expected an integer floor index\n";
    return 2;
  }
  if (!b->floor(floor)) {
    std::cerr << "--floor " << floor << ": the building has no such floor\n";
    return 2;
  }
  CameraParams camera;
  if (auto size = value_after(args, "--size")) {
    if (std::sscanf(size->c_str(), "%dx%d", &camera.width, &camera.height) != 2 || camera.width < 8 || camera.height < 8) {
      std::cerr << "--size '" << *size << "': expected WxH, at least 8x8\n";
      return 2;
    }
  }
  Motion motion(*b);
  if (!motion.place(agent, floor, x, y, yaw)) {
    // Rendering from a pose off the navigable mask is allowed (inspection), at floor height.
    agent.floor = floor, agent.x = x, agent.y = y, agent.yaw = yaw, agent.z = b->floor(floor)->elevation_m;
  }
  if (auto tilt = value_after(args, "--tilt")) agent.tilt = std::stod(*tilt);
  Renderer renderer(*b, camera);
  const Frame frame = renderer.render(agent);
  std::string depth_path = *out;
  const auto dot = depth_path.rfind(".png");
  depth_path = (dot == std::string::npos ? depth_path : depth_path.substr(0, dot)) + ".depth.png";
  if (!write_file(*out, encode_png(frame.rgb)) || !write_file(depth_path, encode_png16(frame.depth_mm, camera.width, camera.height))) {
    std::cerr << "cannot write " << *out << " or " << depth_path << "\n";
    return 1;
  }
  std::cout << "wrote " << *out << " and " << depth_path << "\n";
  return 0;
}

int make_set(const std::vector<std::string>& args) {
  const auto name = value_after(args, "--make-set"), cache = value_after(args, "--cache");
  if (!name || !cache) {
    std::cerr << "usage: sim_bridge --make-set hm3d-like|mp3d-like --cache DIR [--config SETS.yaml]\n";
    return 2;
  }
  const auto defaults = default_set_options(*name);
  if (!defaults) {
    std::cerr << "unknown set '" << *name << "': allowed are hm3d-like, mp3d-like\n";
    return 1;
  }
  // The set's section of the sets config (config/sets.yaml); without one, the documented defaults.
  const auto config = value_after(args, "--config");
  const SetOptions options = config ? load_set_options(Config::load(*config), *name) : *defaults;
  auto set = make_builtin_set(*name, *cache, options);
  if (!set) {
    std::cerr << set.error() << "\n";
    return 1;
  }
  std::cout << "set " << set->name << (set->from_cache ? " (cached)" : " (generated)") << "\n"
            << "buildings: " << set->directory << " (" << set->building_paths.size() << " buildings)\n"
            << "episodes: " << set->episodes_path << " (" << set->episode_count << " episodes)\n"
            << "cross_floor_share: " << options.cross_floor_share << " (" << options.source << ")\n"
            << "difficulty: " << set->difficulty.describe() << "\n";
  return 0;
}

int sample(const std::vector<std::string>& args) {
  const auto path = value_after(args, "--sample-episodes");
  auto b = building::load_building(*path);
  if (!b) {
    std::cerr << b.error() << "\n";
    return 1;
  }
  int count = 50;
  if (auto n = value_after(args, "--count")) count = std::stoi(*n);
  const uint64_t seed = std::stoull(value_after(args, "--seed").value_or("1"));
  const std::string protocol = value_after(args, "--protocol").value_or("stratified");
  // The six Gibson ObjectNav goal categories (SemExp), which HM3D's six also are.
  const std::vector<std::string> categories{"chair", "bed", "plant", "toilet", "tv_monitor", "sofa"};
  std::vector<EpisodeRecord> episodes;
  if (protocol == "stratified") {
    episodes = sample_episodes(*b, categories, count, seed);
  } else if (protocol == "semexp") {
    episodes = sample_semexp_episodes(*b, categories, count, seed);
  } else {
    std::cerr << "sim_bridge: --protocol '" << protocol << "': allowed are stratified, semexp\n";
    return 2;
  }
  for (const auto& e : episodes) std::cout << to_json_line(e) << "\n";
  return 0;
}

}  // namespace

std::optional<int> run_tool(const std::vector<std::string>& args) {
  try {
    if (auto path = value_after(args, "--check")) return check(*path);
    if (has_flag(args, "--check")) {
      std::cerr << "usage: sim_bridge --check FILE.json\n";
      return 2;
    }
    if (has_flag(args, "--render")) return render(args);
    if (has_flag(args, "--make-set")) return make_set(args);
    if (value_after(args, "--sample-episodes")) return sample(args);
  } catch (const std::exception& e) {
    std::cerr << "sim_bridge: " << e.what() << "\n";
    return 1;
  }
  return std::nullopt;
}

}  // namespace fsnav::sim
