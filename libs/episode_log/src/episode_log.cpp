// Reading and writing the per-episode log (fsnav-episode-log/1). OpenCV stays in this file.
#include "fsnav/episode_log/episode_log.hpp"

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "fsnav/json_fields/json_fields.hpp"

namespace fsnav::episode_log {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr uint8_t kPngFree = 255;
constexpr uint8_t kPngObstacle = 0;
constexpr uint8_t kPngUnknown = 128;
constexpr double kValueSteps = 65534.0;

// A malformed log: the message already names the file and the field.
struct LogError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// ---------------------------------------------------------------- writing
json grid_json(const GridTransform& g, int rows, int cols) {
  return {{"origin_x", g.origin_x}, {"origin_y", g.origin_y}, {"resolution", g.resolution}, {"rows", rows},
          {"cols", cols}};
}

json instance_json(const LoggedInstance& i) {
  json footprint = json::array();
  for (const auto& [x, y] : i.footprint) footprint.push_back({x, y});
  return {{"x", i.x},           {"y", i.y},
          {"z", i.z},           {"support", i.support},
          {"confirmed", i.confirmed}, {"best_score", i.best_score},
          {"footprint", footprint}};
}

json instances_json(const std::vector<LoggedInstance>& instances) {
  json out = json::array();
  for (const auto& i : instances) out.push_back(instance_json(i));
  return out;
}

std::string png_name(const char* layer, int floor) { return std::string(layer) + ".f" + std::to_string(floor) + ".png"; }

void write_png(const cv::Mat& image, const fs::path& path) {
  bool ok = false;
  try {
    ok = cv::imwrite(path.string(), image);
  } catch (const cv::Exception&) {
    ok = false;
  }
  if (!ok) throw LogError(path.string() + ": cannot write PNG");
}

cv::Mat occupancy_png(const Layer<MapCell>& layer) {
  cv::Mat image(layer.rows, layer.cols, CV_8UC1);
  for (int r = 0; r < layer.rows; ++r) {
    for (int c = 0; c < layer.cols; ++c) {
      const MapCell cell = layer.at(r, c);
      image.at<uint8_t>(r, c) = cell == MapCell::Free ? kPngFree : cell == MapCell::Obstacle ? kPngObstacle : kPngUnknown;
    }
  }
  return image;
}

cv::Mat value_png(const Layer<float>& layer) {
  cv::Mat image(layer.rows, layer.cols, CV_16UC1);
  for (int r = 0; r < layer.rows; ++r) {
    for (int c = 0; c < layer.cols; ++c) {
      const float v = layer.at(r, c);
      image.at<uint16_t>(r, c) =
          v < 0 ? 0 : static_cast<uint16_t>(1 + std::lround(std::clamp<double>(v, 0.0, 1.0) * kValueSteps));
    }
  }
  return image;
}

cv::Mat rooms_png(const Layer<uint8_t>& layer) {
  cv::Mat image(layer.rows, layer.cols, CV_8UC1);
  std::copy(layer.cells.begin(), layer.cells.end(), image.ptr<uint8_t>());
  return image;
}

json floor_json(const FloorLog& f, const fs::path& dir) {
  json out{{"floor", f.floor}, {"grid", grid_json(f.occupancy.grid, f.occupancy.rows, f.occupancy.cols)}};
  out["occupancy_png"] = png_name("occupancy", f.floor);
  write_png(occupancy_png(f.occupancy), dir / out["occupancy_png"].get<std::string>());
  out["value_png"] = png_name("value", f.floor);
  write_png(value_png(f.value), dir / out["value_png"].get<std::string>());
  if (!f.rooms.empty()) {
    out["rooms"] = {{"grid", grid_json(f.rooms.grid, f.rooms.rows, f.rooms.cols)}, {"png", png_name("rooms", f.floor)}};
    write_png(rooms_png(f.rooms), dir / png_name("rooms", f.floor));
  }
  json frontiers = json::array();
  for (const auto& fr : f.frontiers)
    frontiers.push_back({{"id", fr.id}, {"x", fr.x}, {"y", fr.y}, {"value", fr.value}, {"size_cells", fr.size_cells}});
  out["frontiers"] = frontiers;
  out["goal_instances"] = instances_json(f.goal_instances);
  out["stairs"] = instances_json(f.stairs);
  return out;
}

json episode_json(const EpisodeLog& log, const fs::path& dir) {
  json trajectory = json::array();
  for (const auto& p : log.trajectory)
    trajectory.push_back({{"step", p.step}, {"floor", p.floor}, {"x", p.x}, {"y", p.y}, {"z", p.z}, {"yaw", p.yaw},
                          {"mode", p.mode}, {"action", p.action}});
  json triggers = json::array();
  const auto optional_number = [](const std::optional<double>& v) { return v ? json(*v) : json(nullptr); };
  for (const auto& t : log.triggers)
    triggers.push_back({{"step", t.step}, {"kind", t.kind}, {"floor", t.floor}, {"x", t.x}, {"y", t.y}, {"yaw", t.yaw},
                        {"resolution", t.resolution}, {"fallback", t.fallback}, {"base_choice", t.base_choice},
                        {"model_choice", t.model_choice}, {"base_value", optional_number(t.base_value)},
                        {"model_value", optional_number(t.model_value)}, {"calls", t.calls},
                        {"image_calls", t.image_calls}, {"think_s", t.think_s}});
  json keyframes = json::array();
  for (const auto& k : log.keyframes)
    keyframes.push_back({{"id", k.id}, {"step", k.step}, {"floor", k.floor}, {"x", k.x}, {"y", k.y}, {"yaw", k.yaw}});
  json candidates = json::array();
  for (const auto& c : log.candidates)
    candidates.push_back(
        {{"step", c.step}, {"floor", c.floor}, {"x", c.x}, {"y", c.y}, {"z", c.z}, {"score", c.score}});
  json floors = json::array();
  for (const auto& f : log.floors) floors.push_back(floor_json(f, dir));
  return {{"format", kEpisodeLogFormat},
          {"episode_id", log.episode_id},
          {"arm", log.arm},
          {"building", log.building},
          {"goal_category", log.goal_category},
          {"end", log.end},
          {"stop_reason", log.stop_reason},
          {"steps", log.steps},
          {"calls", log.calls},
          {"triggers_fired", log.triggers_fired},
          {"fallbacks", log.fallbacks},
          {"room_types", log.room_types},
          {"trajectory", trajectory},
          {"triggers", triggers},
          {"keyframes", keyframes},
          {"candidates", candidates},
          {"floors", floors}};
}

// ---------------------------------------------------------------- reading
// Every field is read through the shared reader (libs/json_fields): its errors name the
// file and the field's dotted path.
using json_fields::Field;

constexpr long kMaxLong = 1L << 40;
constexpr long kMaxCells = 100000;

int floor_of(const Field& f) { return static_cast<int>(f["floor"].integer(-1000, 1000)); }

template <class T>
Layer<T> layer_of(const Field& grid) {
  Layer<T> layer;
  layer.grid.origin_x = grid["origin_x"].number();
  layer.grid.origin_y = grid["origin_y"].number();
  layer.grid.resolution = grid["resolution"].positive();
  layer.rows = static_cast<int>(grid["rows"].integer(1, kMaxCells));
  layer.cols = static_cast<int>(grid["cols"].integer(1, kMaxCells));
  return layer;
}

cv::Mat read_png(const fs::path& dir, const Field& name, int depth, int rows, int cols) {
  const std::string file = name.text();
  if (file.empty() || file.find('/') != std::string::npos) name.fail_got("must be a file name in the log directory");
  const fs::path path = dir / file;
  if (!fs::exists(path)) throw LogError(path.string() + " (named by field '" + name.path() + "'): file is missing");
  cv::Mat image;
  try {
    image = cv::imread(path.string(), cv::IMREAD_UNCHANGED);
  } catch (const cv::Exception&) {
    image = cv::Mat();
  }
  if (image.empty()) throw LogError(path.string() + " (field '" + name.path() + "'): not a readable PNG");
  if (image.channels() != 1 || image.depth() != depth)
    throw LogError(path.string() + " (field '" + name.path() + "'): expected a single-channel " +
                   (depth == CV_16U ? "16" : "8") + "-bit PNG");
  if (image.rows != rows || image.cols != cols)
    throw LogError(path.string() + " (field '" + name.path() + "'): " + std::to_string(image.cols) + "×" +
                   std::to_string(image.rows) + " pixels, the grid says " + std::to_string(cols) + "×" +
                   std::to_string(rows));
  return image;
}

Layer<MapCell> read_occupancy(const fs::path& dir, const Field& floor) {
  Layer<MapCell> layer = layer_of<MapCell>(floor["grid"]);
  const cv::Mat png = read_png(dir, floor["occupancy_png"], CV_8U, layer.rows, layer.cols);
  layer.cells.reserve(static_cast<size_t>(layer.rows) * layer.cols);
  for (int r = 0; r < layer.rows; ++r) {
    for (int c = 0; c < layer.cols; ++c) {
      const uint8_t p = png.at<uint8_t>(r, c);
      if (p != kPngFree && p != kPngObstacle && p != kPngUnknown)
        throw LogError((dir / floor["occupancy_png"].text()).string() + ": pixel (" + std::to_string(c) + ", " +
                       std::to_string(r) + ") = " + std::to_string(p) + ", allowed 0 (obstacle), 128 (unknown), 255 (free)");
      layer.cells.push_back(p == kPngFree ? MapCell::Free : p == kPngObstacle ? MapCell::Obstacle : MapCell::Unknown);
    }
  }
  return layer;
}

Layer<float> read_value(const fs::path& dir, const Field& floor, const Layer<MapCell>& occupancy) {
  Layer<float> layer{occupancy.grid, occupancy.rows, occupancy.cols, {}};
  const cv::Mat png = read_png(dir, floor["value_png"], CV_16U, layer.rows, layer.cols);
  layer.cells.reserve(static_cast<size_t>(layer.rows) * layer.cols);
  for (int r = 0; r < layer.rows; ++r) {
    for (int c = 0; c < layer.cols; ++c) {
      const uint16_t p = png.at<uint16_t>(r, c);
      layer.cells.push_back(p == 0 ? kUnseenValue : static_cast<float>((p - 1) / kValueSteps));
    }
  }
  return layer;
}

Layer<uint8_t> read_rooms(const fs::path& dir, const Field& rooms, size_t room_types) {
  Layer<uint8_t> layer = layer_of<uint8_t>(rooms["grid"]);
  const cv::Mat png = read_png(dir, rooms["png"], CV_8U, layer.rows, layer.cols);
  layer.cells.assign(png.ptr<uint8_t>(), png.ptr<uint8_t>() + png.total());
  const uint8_t highest = *std::max_element(layer.cells.begin(), layer.cells.end());
  if (highest > room_types)
    throw LogError((dir / rooms["png"].text()).string() + ": room index " + std::to_string(highest) + " but only " +
                   std::to_string(room_types) + " room_types");
  return layer;
}

LoggedInstance read_instance(const Field& f) {
  LoggedInstance i;
  i.x = f["x"].number();
  i.y = f["y"].number();
  i.z = f["z"].number();
  i.support = static_cast<int>(f["support"].integer(0, kMaxLong));
  i.confirmed = f["confirmed"].boolean();
  i.best_score = static_cast<float>(f["best_score"].number());
  for (const Field& p : f["footprint"].items()) {
    const auto xy = p.numbers(2, "[x, y]");
    i.footprint.emplace_back(xy[0], xy[1]);
  }
  return i;
}

std::vector<LoggedInstance> read_instances(const Field& f) {
  std::vector<LoggedInstance> out;
  for (const Field& i : f.items()) out.push_back(read_instance(i));
  return out;
}

FloorLog read_floor(const fs::path& dir, const Field& f, size_t room_types) {
  FloorLog floor;
  floor.floor = floor_of(f);
  floor.occupancy = read_occupancy(dir, f);
  floor.value = read_value(dir, f, floor.occupancy);
  if (f.has("rooms")) floor.rooms = read_rooms(dir, f["rooms"], room_types);
  for (const Field& fr : f["frontiers"].items()) {
    floor.frontiers.push_back(LoggedFrontier{static_cast<uint32_t>(fr["id"].integer(0, UINT32_MAX)), fr["x"].number(),
                                             fr["y"].number(), fr["value"].number(),
                                             static_cast<int>(fr["size_cells"].integer(0, kMaxLong))});
  }
  floor.goal_instances = read_instances(f["goal_instances"]);
  floor.stairs = read_instances(f["stairs"]);
  return floor;
}

LoggedTrigger read_trigger(const Field& t) {
  LoggedTrigger out;
  out.step = t["step"].integer(-1, kMaxLong);
  out.kind = t["kind"].text();
  out.floor = floor_of(t);
  out.x = t["x"].number(), out.y = t["y"].number(), out.yaw = t["yaw"].number();
  if (!t.has("resolution")) return out;  // a log from before the audit fields
  out.resolution = t["resolution"].one_of({"command", "fallback", "unanswered"});
  out.fallback = t["fallback"].text();
  out.base_choice = t["base_choice"].text();
  out.model_choice = t["model_choice"].text();
  if (!t["base_value"].is_null()) out.base_value = t["base_value"].number();
  if (!t["model_value"].is_null()) out.model_value = t["model_value"].number();
  out.calls = static_cast<uint64_t>(t["calls"].integer(0, kMaxLong));
  out.image_calls = static_cast<uint64_t>(t["image_calls"].integer(0, kMaxLong));
  out.think_s = t["think_s"].number();
  return out;
}

void read_events(const Field& root, EpisodeLog& log) {
  for (const Field& p : root["trajectory"].items())
    log.trajectory.push_back(LoggedPose{p["step"].integer(-1, kMaxLong), floor_of(p), p["x"].number(), p["y"].number(),
                                        p["yaw"].number(), p["mode"].text(), p["action"].text(),
                                        p.has("z") ? p["z"].number() : 0.0});
  for (const Field& t : root["triggers"].items()) log.triggers.push_back(read_trigger(t));
  for (const Field& k : root["keyframes"].items())
    log.keyframes.push_back(LoggedKeyframe{static_cast<uint32_t>(k["id"].integer(0, UINT32_MAX)),
                                           k["step"].integer(-1, kMaxLong), floor_of(k), k["x"].number(),
                                           k["y"].number(), k["yaw"].number()});
  for (const Field& c : root["candidates"].items())
    log.candidates.push_back(LoggedCandidate{c["step"].integer(-1, kMaxLong), floor_of(c), c["x"].number(),
                                             c["y"].number(), c["z"].number(),
                                             static_cast<float>(c["score"].number())});
}

EpisodeLog read_log(const fs::path& dir) {
  const fs::path file = dir / kEpisodeLogFile;
  const std::string name = file.string();
  if (!fs::is_directory(dir)) throw LogError(dir.string() + ": not an episode log directory");
  std::ifstream in(file);
  if (!in) throw LogError(name + ": file is missing or unreadable");
  const json document =
      json_fields::parse_object(std::string(std::istreambuf_iterator<char>(in), {}), name, "an episode log");
  const Field root(document, name);
  root["format"].one_of({kEpisodeLogFormat});
  EpisodeLog log;
  log.episode_id = root["episode_id"].text();
  log.arm = root["arm"].text();
  log.building = root["building"].text();
  log.goal_category = root["goal_category"].text();
  log.end = root["end"].text();
  log.stop_reason = root["stop_reason"].text();
  log.steps = root["steps"].integer(0, kMaxLong);
  log.calls = static_cast<uint64_t>(root["calls"].integer(0, kMaxLong));
  log.triggers_fired = static_cast<uint64_t>(root["triggers_fired"].integer(0, kMaxLong));
  log.fallbacks = static_cast<uint64_t>(root["fallbacks"].integer(0, kMaxLong));
  for (const Field& r : root["room_types"].items()) log.room_types.push_back(r.text());
  if (log.room_types.size() > 255) root["room_types"].fail("must hold at most 255 room types");
  read_events(root, log);
  for (const Field& f : root["floors"].items()) log.floors.push_back(read_floor(dir, f, log.room_types.size()));
  return log;
}

}  // namespace

std::string episode_log_dirname(const std::string& episode_id) {
  std::string out = episode_id;
  for (char& c : out)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
  if (out.empty() || out == "." || out == "..") out = "_" + out;
  return out;
}

Expected<std::string, std::string> write_episode_log(const EpisodeLog& log, const std::string& root_dir) {
  const fs::path dir = fs::path(root_dir) / episode_log_dirname(log.episode_id);
  try {
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec) return unexpected(dir.string() + ": cannot create directory (" + ec.message() + ")");
    const json document = episode_json(log, dir);
    const fs::path file = dir / kEpisodeLogFile;
    std::ofstream out(file);
    out << document.dump() << "\n";
    if (!out) return unexpected(file.string() + ": cannot write");
  } catch (const LogError& e) {
    return unexpected(std::string(e.what()));
  } catch (const json::exception& e) {  // e.g. an id that is not UTF-8
    return unexpected(dir.string() + ": cannot encode the log (" + e.what() + ")");
  }
  return dir.string();
}

Expected<EpisodeLog, std::string> read_episode_log(const std::string& episode_dir) {
  try {
    return read_log(fs::path(episode_dir));
  } catch (const LogError& e) {
    return unexpected(std::string(e.what()));
  } catch (const json_fields::FieldError& e) {
    return unexpected(std::string(e.what()));
  }
}

}  // namespace fsnav::episode_log
