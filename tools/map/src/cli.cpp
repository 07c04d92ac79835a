#include "fsnav/map/cli.hpp"

#include <climits>
#include <filesystem>
#include <optional>

#include "fsnav/common/command_line.hpp"
#include "fsnav/map/render.hpp"
#include "fsnav/map/render3d.hpp"

namespace fsnav::map {
namespace {

namespace fs = std::filesystem;

const Tool kMap{
    .name = "fsnav-map",
    .commands = {{.operands = {"EPISODE_LOG"},
                  .flags = {{"--out", "PNG", "the picture to write"},
                            {"--floor", "F", "the floor to draw (default: where the episode ended)"},
                            {"--episode", "ID", "EPISODE_LOG holds all episode logs: draw this episode's"},
                            {"--building", "PATH", "the building JSON (default: the path the episode was run with)"},
                            {"--buildings", "DIR", "look the building up by name in DIR (DIR/<name>.json or "
                                                   "DIR/<name>/<name>.json)"},
                            {"--3d", "", "draw the episode's 3-D map (memory_store's map3d.bt in the log) in perspective"},
                            {"--bt", "FILE", "with --3d: this .bt instead of the log's map3d.bt"},
                            {"--bt-out", "FILE", "with --3d: also copy the .bt drawn to FILE (for reports)"}},
                  .required = {"--out"}}},
    .notes = "EPISODE_LOG is an episode log directory (reactive_base episode_log.dir/<episode>), or with --episode ID\n"
             "the directory holding all episode logs. A .bt that is not a whole OctoMap OcTree is refused with the reason.\n"
             "exit status: 0 written, 1 a log, building or render error, 2 a usage error",
};

struct Args {
  std::string log;
  std::string out;
  std::optional<int> floor;
  std::optional<std::string> episode;
  std::optional<std::string> building;
  std::optional<std::string> buildings_dir;
  bool three_d = false;
  std::optional<std::string> bt;
  std::optional<std::string> bt_out;
};

Args args_of(const CommandLine& line) {
  Args a;
  a.log = line.operands().at(0);
  a.out = *line.value("--out");
  if (const auto floor = line.integer("--floor", INT_MIN, INT_MAX)) a.floor = static_cast<int>(*floor);
  a.episode = line.value("--episode");
  a.building = line.value("--building");
  a.buildings_dir = line.value("--buildings");
  a.three_d = line.has("--3d");
  a.bt = line.value("--bt");
  a.bt_out = line.value("--bt-out");
  if ((a.bt || a.bt_out) && !a.three_d) throw CommandLineError("--bt and --bt-out need --3d");
  return a;
}

// The building file: --building, else the path the episode ran with, else by name in --buildings.
std::optional<std::string> building_path(const Args& a, const std::string& logged) {
  if (a.building) return a.building;
  if (!logged.empty() && fs::is_regular_file(logged)) return logged;
  if (a.buildings_dir && !logged.empty()) {
    const std::string name = fs::path(logged).stem().string();
    for (const fs::path& p : {fs::path(*a.buildings_dir) / (name + ".json"),
                              fs::path(*a.buildings_dir) / name / (name + ".json")})
      if (fs::is_regular_file(p)) return p.string();
  }
  return std::nullopt;
}

bool write_picture(const std::string& path, const Image& image, std::ostream& err) {
  const fs::path out_path(path);
  if (out_path.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(out_path.parent_path(), ec);
  }
  if (!write_file(path, encode_png(image))) {
    err << "fsnav-map: " << path << ": cannot write\n";
    return false;
  }
  return true;
}

int run_3d(const Args& a, const std::string& dir, const episode_log::EpisodeLog& log, std::ostream& out,
           std::ostream& err) {
  const std::string bt = a.bt ? *a.bt : (fs::path(dir) / episode_log::kMap3dFile).string();
  const auto bytes = read_file(bt);
  if (!bytes) {
    err << "fsnav-map: " << bt << ": " << bytes.error() << "\n";
    return 1;
  }
  auto map = voxel_map::VoxelMap::from_bt(std::string_view(reinterpret_cast<const char*>(bytes->data()), bytes->size()));
  if (!map) {
    err << "fsnav-map: " << bt << ": refused: " << map.error() << "\n";
    return 1;
  }
  Render3dOptions options;
  options.title = log.episode_id;
  const auto picture = render_map3d(*map, log.trajectory, options);
  if (!picture) {
    err << "fsnav-map: " << bt << ": " << picture.error() << "\n";
    return 1;
  }
  if (!write_picture(a.out, *picture, err)) return 1;
  if (a.bt_out && !write_file(*a.bt_out, *bytes)) {
    err << "fsnav-map: " << *a.bt_out << ": cannot write\n";
    return 1;
  }
  out << a.out << ": " << log.episode_id << " in 3-D from " << bt << ", " << picture->width << "×" << picture->height
      << " px\n";
  return 0;
}

int run(const Args& a, std::ostream& out, std::ostream& err) {
  const std::string dir = a.episode ? (fs::path(a.log) / episode_log::episode_log_dirname(*a.episode)).string() : a.log;
  const auto log = episode_log::read_episode_log(dir);
  if (!log) {
    err << "fsnav-map: " << log.error() << "\n";
    return 1;
  }
  if (a.three_d) return run_3d(a, dir, *log, out, err);
  std::optional<building::Building> building;
  if (const auto path = building_path(a, log->building)) {
    auto loaded = building::load_building(*path);
    if (!loaded) {
      err << "fsnav-map: " << loaded.error() << "\n";
      return 1;
    }
    building = std::move(*loaded);
  } else {
    err << "fsnav-map: warning: building '" << log->building
        << "' not found (pass --building PATH or --buildings DIR); drawing without walls and goal boxes\n";
  }
  RenderOptions options;
  options.floor = a.floor;
  const auto picture = render_map(*log, building ? &*building : nullptr, options);
  if (!picture) {
    err << "fsnav-map: " << picture.error() << "\n";
    return 1;
  }
  if (!write_picture(a.out, picture->image, err)) return 1;
  out << a.out << ": " << log->episode_id << " floor " << picture->floor << ", " << picture->image.width << "×"
      << picture->image.height << " px\n";
  return 0;
}

}  // namespace

int run_map_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  return run_tool(kMap, args, out, err, [&](const CommandLine& line) { return run(args_of(line), out, err); });
}

}  // namespace fsnav::map
