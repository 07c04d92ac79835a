#include "fsnav/map/cli.hpp"

#include <filesystem>
#include <optional>
#include <stdexcept>

#include "fsnav/map/render.hpp"

namespace fsnav::map {
namespace {

namespace fs = std::filesystem;

const char* kUsage =
    "usage: fsnav-map EPISODE_LOG --out PNG [--floor F] [--episode ID] [--building PATH] [--buildings DIR]\n"
    "  EPISODE_LOG   an episode log directory (reactive_base episode_log.dir/<episode>), or with\n"
    "                --episode ID the directory holding all episode logs\n"
    "  --floor F     the floor to draw (default: where the episode ended)\n"
    "  --building    the building JSON (default: the path the episode was run with)\n"
    "  --buildings   look the building up by name in DIR (DIR/<name>.json or DIR/<name>/<name>.json)\n";

struct Args {
  std::string log;
  std::string out;
  std::optional<int> floor;
  std::optional<std::string> episode;
  std::optional<std::string> building;
  std::optional<std::string> buildings_dir;
};

struct UsageError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

int parse_floor(const std::string& text) {
  size_t used = 0;
  int value = 0;
  try {
    value = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size()) throw UsageError("--floor '" + text + "': expected an integer");
  return value;
}

Args parse(const std::vector<std::string>& args) {
  Args a;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    const bool flag = arg.size() > 2 && arg.rfind("--", 0) == 0;
    if (flag && i + 1 >= args.size()) throw UsageError(arg + " needs a value");
    if (arg == "--out") a.out = args[++i];
    else if (arg == "--floor") a.floor = parse_floor(args[++i]);
    else if (arg == "--episode") a.episode = args[++i];
    else if (arg == "--building") a.building = args[++i];
    else if (arg == "--buildings") a.buildings_dir = args[++i];
    else if (flag) throw UsageError("unknown flag " + arg);
    else if (a.log.empty()) a.log = arg;
    else throw UsageError("unexpected argument '" + arg + "' (one EPISODE_LOG only)");
  }
  if (a.log.empty()) throw UsageError("missing EPISODE_LOG");
  if (a.out.empty()) throw UsageError("missing --out PNG");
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

int run(const Args& a, std::ostream& out, std::ostream& err) {
  const std::string dir = a.episode ? (fs::path(a.log) / episode_log::episode_log_dirname(*a.episode)).string() : a.log;
  const auto log = episode_log::read_episode_log(dir);
  if (!log) {
    err << "fsnav-map: " << log.error() << "\n";
    return 1;
  }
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
  const fs::path out_path(a.out);
  if (out_path.has_parent_path()) {
    std::error_code ec;
    fs::create_directories(out_path.parent_path(), ec);
  }
  if (!write_file(a.out, encode_png(picture->image))) {
    err << "fsnav-map: " << a.out << ": cannot write\n";
    return 1;
  }
  out << a.out << ": " << log->episode_id << " floor " << picture->floor << ", " << picture->image.width << "×"
      << picture->image.height << " px\n";
  return 0;
}

}  // namespace

int run_map_cli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  Args parsed;
  try {
    parsed = parse(args);
  } catch (const UsageError& e) {
    err << "fsnav-map: " << e.what() << "\n" << kUsage;
    return 2;
  }
  return run(parsed, out, err);
}

}  // namespace fsnav::map
