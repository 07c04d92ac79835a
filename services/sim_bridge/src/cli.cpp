#include "fsnav/sim_bridge/cli.hpp"

#include <cstdio>
#include <iostream>
#include <sstream>

#include "fsnav/building/building.hpp"
#include "fsnav/common/image.hpp"
#include "fsnav/episodes/episodes.hpp"
#include "fsnav/sim_bridge/episode_sampler.hpp"
#include "fsnav/sim_bridge/episode_sets.hpp"
#include "fsnav/sim_bridge/motion.hpp"
#include "fsnav/sim_bridge/navigation.hpp"
#include "fsnav/sim_bridge/renderer.hpp"

namespace fsnav::sim_bridge {

namespace {

// Each tool mode with the flags that only it reads: one of them without its mode is an error,
// not a flag the service would silently ignore.
struct ToolMode {
  std::string flag;
  std::vector<std::string> own_flags;
};

const std::vector<ToolMode>& tool_modes() {
  static const std::vector<ToolMode> modes{
      {"--check", {}},
      {"--render", {"--floor", "--pose", "--out", "--size", "--tilt"}},
      {"--make-set", {"--cache", "--config"}},
      {"--sample-episodes", {"--count", "--seed", "--protocol"}},
  };
  return modes;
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

int render(const CommandLine& args) {
  const auto path = args.value("--render"), out = args.value("--out"), pose = args.value("--pose");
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
    floor = std::stoi(args.value_or("--floor", "0"));
  } catch (const std::exception&) {
    std::cerr << "--floor: expected an integer floor index\n";
    return 2;
  }
  if (!b->floor(floor)) {
    std::cerr << "--floor " << floor << ": the building has no such floor\n";
    return 2;
  }
  CameraParams camera;
  if (auto size = args.value("--size")) {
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
  if (auto tilt = args.value("--tilt")) agent.tilt = std::stod(*tilt);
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

int make_set(const CommandLine& args) {
  const auto name = args.value("--make-set"), cache = args.value("--cache");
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
  const auto config = args.value("--config");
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

int sample(const CommandLine& args) {
  const auto path = args.value("--sample-episodes");
  auto b = building::load_building(*path);
  if (!b) {
    std::cerr << b.error() << "\n";
    return 1;
  }
  int count = 50;
  if (auto n = args.value("--count")) count = std::stoi(*n);
  const uint64_t seed = std::stoull(args.value_or("--seed", "1"));
  const std::string protocol = args.value_or("--protocol", "stratified");
  // The six Gibson ObjectNav goal categories (SemExp), which HM3D's six also are.
  const std::vector<std::string> categories{"chair", "bed", "plant", "toilet", "tv_monitor", "sofa"};
  std::vector<episodes::Episode> episodes;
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

const std::vector<Flag>& tool_flags() {
  static const std::vector<Flag> flags{
      {"--check", "FILE", "tool: load and validate a fsnav-building/1 file, then exit"},
      {"--render", "FILE", "tool: render a frame of FILE (with --floor, --pose, --out, --size, --tilt)"},
      {"--floor", "F", "--render: the floor index (default 0)"},
      {"--pose", "X,Y,YAW", "--render: the camera pose, metres and radians"},
      {"--out", "PNG", "--render: the RGB frame; the depth goes beside it as .depth.png"},
      {"--size", "WxH", "--render: the image size, at least 8x8"},
      {"--tilt", "RAD", "--render: the camera tilt"},
      {"--make-set", "NAME",
       "tool: generate or reuse a built-in set, hm3d-like or mp3d-like (with --cache, --config)"},
      {"--cache", "DIR", "--make-set: the sets cache"},
      {"--config", "SETS.yaml", "--make-set: the sets config (default: the documented defaults)"},
      {"--sample-episodes", "FILE",
       "tool: print sampled episodes of FILE as JSON Lines (with --count, --seed, --protocol)"},
      {"--count", "N", "--sample-episodes: how many (default 50)"},
      {"--seed", "S", "--sample-episodes: the seed (default 1)"},
      {"--protocol", "NAME", "--sample-episodes: the sampling protocol, default stratified", {"stratified", "semexp"}},
  };
  return flags;
}

std::optional<int> run_tool(const CommandLine& args) {
  const ToolMode* mode = nullptr;
  for (const ToolMode& m : tool_modes()) {
    if (args.has(m.flag) && !mode) mode = &m;
  }
  for (const ToolMode& m : tool_modes()) {
    for (const std::string& flag : m.own_flags) {
      if (args.has(flag) && &m != mode) {
        std::cerr << "sim_bridge: " << flag << " is a flag of " << m.flag << " only\n"
                  << "(sim_bridge --help prints the usage)\n";
        return 2;
      }
    }
  }
  if (!mode) return std::nullopt;
  try {
    if (mode->flag == "--check") return check(*args.value("--check"));
    if (mode->flag == "--render") return render(args);
    if (mode->flag == "--make-set") return make_set(args);
    return sample(args);
  } catch (const std::exception& e) {
    std::cerr << "sim_bridge: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace fsnav::sim_bridge
