#pragma once
// The slow layer against the real model path, as processes on loopback: sim_bridge running
// one episode of a generated building, vlm_proxy with the `sim` backend asking that episode's
// oracle over DDS, and whichever of memory_store / deliberator / verification_gate a test
// needs. The test itself stands in for the reactive base: it writes the memory and sends
// triggers and gate requests. The sim backend is configured without faults and with
// accuracy 1, so every answer is the ground truth and each assertion is exact.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "fsnav/building/building.hpp"
#include "fsnav/common/dds/reader.hpp"
#include "fsnav/common/dds/request_reply.hpp"
#include "fsnav/common/dds/writer.hpp"
#include "fsnav/common/image.hpp"
#include "fsnav/common/process.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/sim_bridge/generator.hpp"
#include "fsnav/sim_bridge/navigation.hpp"
#include "fsnav/slow/ports.hpp"
#include "support/temp_dir.hpp"

namespace fsnav::integration {

using namespace std::chrono_literals;
namespace fs = std::filesystem;

inline const std::string kRunId = "integ";
inline const std::string kArm = "full";
inline constexpr double kHfovRad = 79.0 * std::numbers::pi / 180.0;

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

inline double wrap_pi(double a) { return std::remainder(a, 2 * std::numbers::pi); }

using fsnav::testing::TempDir;
using fsnav::testing::write_text;

// A generated building on disk, and the ground truth the scenarios are placed with.
struct World {
  std::string path;
  building::Building building;
};

inline World make_world(const std::string& dir, int floors, uint64_t seed, double width_m = 14, double depth_m = 10) {
  sim_bridge::GeneratorParams g;
  g.name = "integ";
  g.seed = seed;
  g.floors = floors;
  g.width_m = width_m;
  g.depth_m = depth_m;
  auto path = building::write_building(sim_bridge::generate_building(g), dir);
  if (!path) throw std::runtime_error(path.error());
  auto building = building::load_building(*path);
  if (!building) throw std::runtime_error(building.error());
  return {*path, std::move(*building)};
}

// Navigable points of a floor on a coarse lattice (every `stride` cells), cell centres.
inline std::vector<Eigen::Vector2d> navigable_points(const building::Floor& f, int stride = 4) {
  std::vector<Eigen::Vector2d> out;
  for (int r = 0; r < f.rows(); r += stride)
    for (int c = 0; c < f.cols(); c += stride)
      if (f.navigable.at(r, c)) out.push_back(f.grid.cell_center({r, c}));
  return out;
}

// The processes one test starts, each logging to <dir>/<name>.log.
struct StackParts {
  bool memory = false;
  bool deliberator = false;
  bool gate = false;
  bool base = false;  // reactive_base itself: then the test only starts the episode
};

class SlowStack {
 public:
  SlowStack(int domain, const TempDir& dir, StackParts parts) : domain_(domain), dir_(dir) {
    write_common_configs();
    sim_.emplace(start("sim_bridge"));
    if (parts.memory) memory_.emplace(start("memory_store"));
    proxy_.emplace(start("vlm_proxy", {"--listen", "127.0.0.1:0", "--port-file", dir_.file("proxy.port")}));
    for (int i = 0; i < 1500 && slurp(dir_.file("proxy.port")).empty(); ++i) std::this_thread::sleep_for(10ms);
    const std::string port = slurp(dir_.file("proxy.port"));
    if (port.empty()) throw std::runtime_error("vlm_proxy wrote no port: " + log("vlm_proxy"));
    proxy_address_ = "127.0.0.1:" + std::to_string(std::stoi(port));
    write_slow_configs();
    if (parts.deliberator) deliberator_.emplace(start("deliberator"));
    if (parts.gate) gate_.emplace(start("verification_gate"));
    if (parts.base) base_.emplace(start("reactive_base"));
  }

  ~SlowStack() {
    for (auto* p : {&base_, &gate_, &deliberator_, &proxy_, &memory_, &sim_})
      if (*p) (*p)->stop();
  }

  int domain() const { return domain_; }
  const std::string& proxy_address() const { return proxy_address_; }
  std::string log(const std::string& name) const { return slurp(dir_.file(name + ".log")); }
  // Every process's log, for a failure message.
  std::string logs() const {
    std::string out;
    for (const char* name : {"sim_bridge", "vlm_proxy", "memory_store", "deliberator", "verification_gate", "reactive_base"}) {
      const std::string text = log(name);
      if (!text.empty()) out += std::string("---- ") + name + "\n" + text;
    }
    return out;
  }
  // The proxy, killed outright (no clean shutdown): the outage the fail-open paths are for.
  void kill_proxy() {
    proxy_->signal(SIGKILL);
    proxy_->wait(5s);
  }

 private:
  Process start(const std::string& name, std::vector<std::string> extra = {}) {
    std::vector<std::string> args{"--domain", std::to_string(domain_), "--config-dir", dir_.str(), "--log-level", "info"};
    args.insert(args.end(), extra.begin(), extra.end());
    return Process(ProcessSpec{std::string(FSNAV_BIN_DIR) + "/" + name, args, {}, dir_.file(name + ".log"),
                               dir_.file(name + ".log")});
  }

  void copy_config(const std::string& name) {
    auto text = read_file(std::string(FSNAV_SOURCE_DIR) + "/config/" + name);
    if (!text) throw std::runtime_error(text.error());
    write_file(dir_.file(name), *text);
  }

  void write_common_configs() {
    copy_config("perception.yaml");
    copy_config("memory_store.yaml");
    copy_config("reactive_base.yaml");  // in fast mode it waits for the slow layer up to the *_fast_ms limits
    write_text(dir_.file("sim_bridge.yaml"),
               "mode: fast\nactuation_s: 0.25\ncamera: {width: 160, height: 120, hfov_deg: 79, min_depth_m: 0.5, "
               "max_depth_m: 5.0, height_m: 0.88}\nrgb_encoding: jpeg\nrgb_delivery: on_request\njpeg_quality: 80\ncache_dir: " +
                   dir_.str() + "\nrepublish_s: 0.5\n");
    write_text(dir_.file("vlm_proxy.yaml"), R"(listen: 127.0.0.1:0
admin_token_file: admin.token
backend: sim
budgets: {deliberation_calls: 20, deliberation_image_calls: 10, gate_calls: 60, floor_calls: 4, decision_limit_s: 180}
breaker: {failure_threshold: 3, cooldown_s: 30}
latency_buckets_s: [1, 2, 4, 8]
default_deadline_s: 30
backends:
  sim: {config_file: vlm_sim.yaml}
)");
    // The production affinities, perfect accuracy, no faults: answers are the ground truth.
    write_text(dir_.file("vlm_sim.yaml"), R"(seed: 7
latency: {text_call_s: 2.5, per_image_s: 0.6, jitter_s: 0.4, sleep: false}
faults: {error_rate: 0, timeout_rate: 0, timeout_s: 60, malformed_rate: 0, fence_rate: 0.5}
accuracy: {text: 1, image: 1, dilution_per_image: 0, min: 1, verify_text: 1, rescan_false_alarm: 0}
view: {range_m: 5.0, hfov_deg: 79}
oracle_timeout_s: 10.0
affinity:
  bed: [bedroom]
  toilet: [bathroom, sink, shower, bathtub]
  sofa: [living room, living_room, lounge, tv_monitor]
  tv_monitor: [living room, living_room, sofa, lounge]
  plant: [living room, living_room, balcony, garden]
  chair: [dining room, dining_room, office, kitchen, table]
)");
  }

  void write_slow_configs() {
    const std::string source = FSNAV_SOURCE_DIR;
    write_text(dir_.file("deliberator.yaml"),
               "proxy_address: " + proxy_address_ + "\nskills_dir: " + source + "/skills\nknowledge_graph: " + source +
                   "/config/knowledge_graph.yaml\nreload_check_s: 5\ncall_timeout_s: 5\nmemory_timeout_s: 10\n"
                   "retrigger_min_steps: 15\n"
                   "recovery: {same_stall_steps: 60, same_stall_radius_m: 1.0, forward_steps: 4, turn_deg: 30, "
                   "disable_radius_m: 1.0}\n"
                   "frontier: {max_candidates: 4, validity_steps: 80, one_shot_max_images: 4, retrieve_items: 8, "
                   "objects_per_candidate: 5, text_commit_needs_view: true}\n"
                   "rescan: {per_floor: 2, montage_tiles: 8, validity_steps: 100}\n");
    write_text(dir_.file("verification_gate.yaml"),
               "proxy_address: " + proxy_address_ +
                   "\ncall_timeout_s: 5\ncap_per_episode: 40\nreject_min_confidence: 0.6\n"
                   "prompt: 'Is the object in the centre of the crop a {{category}}? Reply as JSON.'\n");
  }

  int domain_;
  const TempDir& dir_;
  std::string proxy_address_;
  std::optional<Process> sim_, memory_, proxy_, deliberator_, gate_, base_;
};

// The test's own participant: it plays the evaluator (episode spec), the reactive base
// (memory writes, triggers, gate requests) and, to set scenarios up, asks the oracle itself.
class Driver {
 public:
  explicit Driver(int domain)
      : participant_(domain, "integ-driver"),
        specs_(participant_, topics::kEpisodeSpec),
        observations_(participant_, topics::kObservation),
        keyframes_(participant_, topics::kKeyframe),
        semantics_(participant_, topics::kMemoryObservation),
        oracle_(participant_, topics::kOracleQuery, topics::kOracleReply, "integ-oracle"),
        memory_(participant_, topics::kMemoryQuery, topics::kMemoryReply, "integ-memory"),
        triggers_(participant_, topics::kTrigger, topics::kCommand, "reactive_base"),
        gate_(participant_, topics::kGateRequest, topics::kGateReply, "reactive_base") {}

  const std::string& episode_id() const { return episode_id_; }
  dds::Participant& participant() { return participant_; }
  std::string run_key() const { return slow::proxy_run_key(kRunId, kArm, episode_id_); }

  // Publishes the spec and waits until sim_bridge runs the episode (its step-0 observation).
  ::testing::AssertionResult start_episode(const World& world, const std::string& id, const std::string& goal,
                                           int floor, double x, double y, double yaw, int max_steps = 500) {
    episode_id_ = id;
    newest_keyframe_id_ = 0;
    floor_grids_.clear();
    for (const building::Floor& f : world.building.floors) floor_grids_.push_back(memory_grid(f));
    dds::Sample<fsnav_msg_EpisodeSpec> spec;
    dds::assign(spec->episode_id, id);
    dds::assign(spec->run_id, kRunId);
    dds::assign(spec->arm, kArm);
    dds::assign(spec->building, world.path);
    dds::assign(spec->goal_category, goal);
    spec->floor = floor;
    spec->start = fsnav_msg_OdomPose{x, y, 0, yaw};
    spec->max_steps = max_steps;
    spec->seed = 11;
    spec->ablation =
        fsnav_msg_AblationSwitches{fsnav_msg_FRONTIER_DELIBERATE_FAR, fsnav_msg_EVIDENCE_ADAPTIVE, true, true, true, true};
    if (!specs_.wait_for_readers(1, 15s)) return ::testing::AssertionFailure() << "nobody reads episode specs";
    specs_.write(spec);
    const auto until = std::chrono::steady_clock::now() + 20s;
    while (std::chrono::steady_clock::now() < until) {
      observations_.wait(50ms);
      for (auto& o : observations_.take_all())
        if (id == o.data->episode_id) return ::testing::AssertionSuccess();
    }
    return ::testing::AssertionFailure() << "sim_bridge never ran episode " << id;
  }

  // Waits until a request/reply peer serves (`replier_present`), up to 20 s.
  template <class Requester>
  static bool wait_for(Requester& requester) {
    const auto until = std::chrono::steady_clock::now() + 20s;
    while (!requester.replier_present() && std::chrono::steady_clock::now() < until) std::this_thread::sleep_for(20ms);
    return requester.replier_present();
  }
  bool wait_for_deliberator() { return wait_for(triggers_); }
  bool wait_for_gate() { return wait_for(gate_); }
  // Waits until `count` processes read episode specs (the base is the last to join).
  bool wait_for_spec_readers(uint32_t count) { return specs_.wait_for_readers(count, 20s); }
  bool wait_for_memory() { return wait_for(memory_) && keyframes_.wait_for_readers(1, 20s) &&
                                  semantics_.wait_for_readers(1, 20s); }

  // The oracle's answer about the running episode, as the proxy's sim backend gets it.
  nlohmann::json ask_oracle(fsnav_msg_OracleKind kind, int floor, double x, double y, double yaw,
                            const std::string& category = "") {
    if (!wait_for(oracle_)) throw std::runtime_error("no oracle");
    dds::Sample<fsnav_msg_OracleQuery> q;
    dds::assign(q->episode_id, episode_id_);
    q->kind = kind;
    q->floor = floor;
    q->pose = fsnav_msg_OdomPose{x, y, 0, yaw};
    q->from_x = x;
    q->from_y = y;
    dds::assign(q->category, category);
    auto reply = oracle_.call(*q, 5000ms);
    if (!reply || !(*reply)->ok) throw std::runtime_error("oracle did not answer");
    return nlohmann::json::parse(std::string((*reply)->answer_json));
  }

  // A keyframe as the base writes it: a small grey thumbnail at `pose`.
  void write_keyframe(uint32_t id, long step, int floor, double x, double y, double yaw) {
    Image thumbnail = make_image(160, 120, 3);
    std::fill(thumbnail.pixels.begin(), thumbnail.pixels.end(), static_cast<uint8_t>(40 + 10 * id));
    dds::Sample<fsnav_msg_Keyframe> k;
    dds::assign(k->episode_id, episode_id_);
    k->step = static_cast<int32_t>(step);
    k->keyframe_id = id;
    k->floor = floor;
    k->pose = fsnav_msg_OdomPose{x, y, 0, yaw};
    k->hfov_rad = static_cast<float>(kHfovRad);
    dds::assign_sequence(k->jpeg, encode_jpeg(thumbnail, 80));
    keyframes_.write(k);
    newest_keyframe_id_ = std::max(newest_keyframe_id_, id);
  }

  // Room votes over a disc of occupancy cells around (x, y), as a view's footprint.
  void write_room(const building::Floor& floor, long step, uint32_t keyframe_id, double x, double y, double radius_m,
                  const std::string& room) {
    const GridTransform grid = memory_grid(floor);
    auto s = semantic_observation(step, floor.index, fsnav_msg_OdomPose{x, y, 0, 0}, keyframe_id);
    dds::resize_sequence(s->room_probabilities, 1);
    dds::assign(s->room_probabilities._buffer[0].room_type, room);
    s->room_probabilities._buffer[0].probability = 1.0f;
    std::vector<fsnav_msg_CellIndex> cells;
    const Cell centre = grid.world_to_cell(x, y);
    const int reach = static_cast<int>(radius_m / grid.resolution);
    for (int dr = -reach; dr <= reach; ++dr)
      for (int dc = -reach; dc <= reach; ++dc)
        if (dr * dr + dc * dc <= reach * reach) cells.push_back({centre.row + dr, centre.col + dc});
    dds::assign_sequence(s->footprint, cells);
    semantics_.write(s);
  }

  // The memory's reply to one query of the running episode.
  std::optional<dds::Sample<fsnav_msg_MemoryReply>> memory(fsnav_msg_MemoryQueryKind kind, int floor, double x,
                                                           double y, uint32_t keyframe_id, int max_items = 8) {
    dds::Sample<fsnav_msg_MemoryQuery> q;
    dds::assign(q->episode_id, episode_id_);
    q->kind = kind;
    q->floor = floor;
    q->x = x;
    q->y = y;
    q->keyframe_id = keyframe_id;
    q->max_items = static_cast<uint16_t>(max_items);
    auto reply = memory_.call(*q, 2000ms);
    if (!reply) return std::nullopt;
    return std::move(*reply);
  }

  // Waits until the memory has applied the keyframe `id` (writes are asynchronous).
  bool keyframe_stored(uint32_t id) {
    const auto until = std::chrono::steady_clock::now() + 10s;
    while (std::chrono::steady_clock::now() < until) {
      auto r = memory(fsnav_msg_MEMORY_RECALL_VIEW, 0, 0, 0, id);
      if (r && (*r)->status == fsnav_msg_STATUS_OK) return true;
      std::this_thread::sleep_for(20ms);
    }
    return false;
  }

  // Waits until the memory's room estimate at (x, y) is `room`.
  bool room_known(int floor, double x, double y, const std::string& room) {
    const auto until = std::chrono::steady_clock::now() + 10s;
    while (std::chrono::steady_clock::now() < until) {
      auto r = memory(fsnav_msg_MEMORY_RETRIEVE, floor, x, y, 0);
      if (r && room == (*r)->room_estimate) return true;
      std::this_thread::sleep_for(20ms);
    }
    return false;
  }

  // A trigger of the running episode, as the base fills it.
  dds::Sample<fsnav_msg_Trigger> trigger(fsnav_msg_TriggerKind kind, long step, int floor, double x, double y,
                                         double yaw) const {
    dds::Sample<fsnav_msg_Trigger> t;
    dds::assign(t->episode_id, episode_id_);
    t->step = static_cast<int32_t>(step);
    t->kind = kind;
    t->pose = fsnav_msg_OdomPose{x, y, 0, yaw};
    t->floor = floor;
    return t;
  }

  // As the base does, the step's observation (here without a view) goes out before its
  // trigger: the memory answers the deliberator's queries of step k once it has it.
  Expected<dds::Sample<fsnav_msg_Command>, dds::RequestError> deliberate(dds::Sample<fsnav_msg_Trigger>& t) {
    semantics_.write(semantic_observation(t->step, t->floor, t->pose, newest_keyframe_id_));
    return triggers_.call(*t, 30000ms);
  }

  Expected<dds::Sample<fsnav_msg_GateReply>, dds::RequestError> verify(uint32_t candidate, long step,
                                                                      const std::string& category, int floor,
                                                                      double x, double y) {
    Image crop = make_image(64, 64, 3);
    dds::Sample<fsnav_msg_GateRequest> r;
    dds::assign(r->episode_id, episode_id_);
    r->step = static_cast<int32_t>(step);
    r->candidate_id = candidate;
    dds::assign(r->detection.category, category);
    r->detection.score = 0.7f;
    r->detection.box = fsnav_msg_BoundingBox{40, 30, 100, 90};
    r->detection.median_depth_m = 2.0f;
    dds::assign_sequence(r->crop_jpeg, encode_jpeg(crop, 80));
    r->x = x;
    r->y = y;
    r->floor = floor;
    return gate_.call(*r, 20000ms);
  }

 private:
  // The memory's view of a floor: a 5 cm grid with a margin around the building's own.
  static GridTransform memory_grid(const building::Floor& floor) {
    return GridTransform{floor.grid.origin_x - 5.0, floor.grid.origin_y - 5.0, 0.05};
  }

  // An observation of `step` without footprint, room votes or objects.
  dds::Sample<fsnav_msg_SemanticObservation> semantic_observation(long step, int floor, const fsnav_msg_OdomPose& pose,
                                                                  uint32_t keyframe_id) const {
    const GridTransform& grid = floor_grids_.at(static_cast<size_t>(floor));
    dds::Sample<fsnav_msg_SemanticObservation> s;
    dds::assign(s->episode_id, episode_id_);
    s->step = static_cast<int32_t>(step);
    s->floor = floor;
    s->pose = pose;
    s->keyframe_id = keyframe_id;
    s->grid_origin_x = grid.origin_x;
    s->grid_origin_y = grid.origin_y;
    s->grid_resolution_m = grid.resolution;
    return s;
  }

  dds::Participant participant_;
  dds::Writer<fsnav_msg_EpisodeSpec> specs_;
  dds::Reader<fsnav_msg_Observation> observations_;
  dds::Writer<fsnav_msg_Keyframe> keyframes_;
  dds::Writer<fsnav_msg_SemanticObservation> semantics_;
  dds::Requester<fsnav_msg_OracleQuery, fsnav_msg_OracleReply> oracle_;
  dds::Requester<fsnav_msg_MemoryQuery, fsnav_msg_MemoryReply> memory_;
  dds::Requester<fsnav_msg_Trigger, fsnav_msg_Command> triggers_;
  dds::Requester<fsnav_msg_GateRequest, fsnav_msg_GateReply> gate_;
  std::string episode_id_;
  std::vector<GridTransform> floor_grids_;  // by floor index, from the running episode's building
  uint32_t newest_keyframe_id_ = 0;
};

}  // namespace fsnav::integration
