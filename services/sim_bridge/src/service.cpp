#include "fsnav/sim_bridge/service.hpp"

#include <spdlog/spdlog.h>

#include <cmath>
#include <filesystem>
#include <optional>
#include <thread>

#include "fsnav/common/dds/borrowed_sequence.hpp"
#include "fsnav/common/dds/reader.hpp"
#include "fsnav/common/dds/request_reply.hpp"
#include "fsnav/common/dds/waitset.hpp"
#include "fsnav/common/dds/writer.hpp"
#include "fsnav/common/jpeg_encoder.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/sim_bridge/oracle.hpp"

namespace fsnav::sim_bridge {

namespace {

// `rgb` into `seq` as JPEG (from `encoder`'s buffer) or raw (the frame's own pixels), borrowed,
// not copied: the sample must be written, or re-sent, before the frame or the buffer changes.
template <class Sequence>
fsnav_msg_ImageEncoding borrow_rgb(Sequence& seq, const Image& rgb, const SimSettings& settings, JpegEncoder& encoder) {
  if (!settings.rgb_jpeg) {
    dds::borrow_sequence(seq, rgb.pixels.data(), rgb.pixels.size());
    return fsnav_msg_IMAGE_RGB8;
  }
  const std::span<const uint8_t> jpeg = encoder.encode(rgb, settings.jpeg_quality);
  dds::borrow_sequence(seq, jpeg.data(), jpeg.size());
  return fsnav_msg_IMAGE_JPEG;
}

}  // namespace

SimSettings load_sim_settings(const Config& config) {
  config.expect_only(
      {"mode", "actuation_s", "camera", "rgb_encoding", "rgb_delivery", "jpeg_quality", "cache_dir", "republish_s"});
  SimSettings s;
  s.real_time = config.get_one_of("mode", {"fast", "real_time"}) == "real_time";
  s.actuation_s = config.get_double("actuation_s", 0, 10);
  const Config c = config.section("camera");
  c.expect_only({"width", "height", "hfov_deg", "min_depth_m", "max_depth_m", "height_m"});
  s.camera.width = static_cast<int>(c.get_int("width", 16, 4096));
  s.camera.height = static_cast<int>(c.get_int("height", 16, 4096));
  s.camera.hfov_rad = c.get_double("hfov_deg", 10, 170) * M_PI / 180.0;
  s.camera.min_depth_m = c.get_double("min_depth_m", 0, 10);
  s.camera.max_depth_m = c.get_double("max_depth_m", 0.1, 65);
  s.camera.height_m = c.get_double("height_m", 0.1, 2.4);
  if (s.camera.max_depth_m <= s.camera.min_depth_m)
    throw ConfigError(config.source() + ": key 'camera.max_depth_m': must exceed camera.min_depth_m");
  s.rgb_jpeg = config.get_one_of("rgb_encoding", {"jpeg", "raw"}) == "jpeg";
  s.rgb_on_request = config.get_one_of("rgb_delivery", {"every_step", "on_request"}) == "on_request";
  s.jpeg_quality = static_cast<int>(config.get_int("jpeg_quality", 10, 100));
  s.cache_dir = config.get_string("cache_dir");
  s.republish_s = config.get_double("republish_s", 0.05, 60);
  return s;
}

struct SimService::Io {
  explicit Io(dds::Participant& p)
      : participant(p),
        specs(p, topics::kEpisodeSpec),
        actions(p, topics::kAction),
        oracle(p, topics::kOracleQuery, topics::kOracleReply),
        frames(p, topics::kFrameRequest, topics::kFrameReply),
        observations(p, topics::kObservation),
        perception(p, topics::kPerception),
        clock(p, topics::kClock),
        results(p, topics::kEpisodeResult),
        memory_queries(p, topics::kMemoryQuery),
        memory_replies(p, topics::kMemoryReply),
        wakeup(p) {
    // poll() serves the readers in its own order; the waitset only ends its sleep.
    for (dds_entity_t reader : {actions.handle(), specs.handle(), oracle.requests().handle(), frames.requests().handle()})
      wakeup.attach(reader, [] {});
  }
  dds::Participant& participant;
  dds::Reader<fsnav_msg_EpisodeSpec> specs;
  dds::Reader<fsnav_msg_Action> actions;
  dds::Replier<fsnav_msg_OracleQuery, fsnav_msg_OracleReply> oracle;
  dds::Replier<fsnav_msg_FrameRequest, fsnav_msg_FrameReply> frames;
  dds::Writer<fsnav_msg_Observation> observations;
  dds::Writer<fsnav_msg_PerceptionFrame> perception;
  dds::Writer<fsnav_msg_Clock> clock;
  dds::Writer<fsnav_msg_EpisodeResult> results;
  // The memory's recalls, read for RecallAudit only (the sim is not their addressee).
  dds::Reader<fsnav_msg_MemoryQuery> memory_queries;
  dds::Reader<fsnav_msg_MemoryReply> memory_replies;
  dds::WaitSet wakeup;  // data on any reader poll() serves; a frame request is answered at once
  JpegEncoder jpeg;  // one for every step: its handle and output buffer are reused
  JpegEncoder frame_jpeg;  // the images sent on request: `jpeg`'s buffer may be borrowed by last_observation
  fsnav_msg_EpisodeCounters last_counters{};
  // The current step as published, for re-sending it unchanged. The observation borrows its
  // images (the episode's frame, `jpeg`'s buffer: see publish_step), so it is dropped with
  // the episode.
  std::optional<dds::Sample<fsnav_msg_Observation>> last_observation;
  std::optional<dds::Sample<fsnav_msg_PerceptionFrame>> last_frame;
  // The current step's render, for its image on request: the episode keeps it unchanged until
  // the next observe(), and a second observe() would draw the step's perception noise again.
  const StepView* last_view = nullptr;
  void forget_step() {
    last_observation.reset();
    last_frame.reset();
    last_view = nullptr;
  }
};

SimService::SimService(dds::Participant& participant, SimSettings settings, PerceptionParams perception)
    : settings_(std::move(settings)),
      perception_(std::move(perception)),
      io_(std::make_unique<Io>(participant)),
      recall_audit_(settings_.camera.hfov_rad, settings_.camera.max_depth_m) {
  spdlog::info("sim_bridge ready: {} mode, camera {}x{}, perception {:.1f} ms/frame, {:.1f} of {:.0f} GB on the {}",
               settings_.real_time ? "real-time" : "fast", settings_.camera.width, settings_.camera.height,
               perception_.params().compute.frame_ms(), perception_.params().compute.memory_gb(),
               perception_.params().compute.gpu_memory_gb, perception_.params().compute.gpu);
}

SimService::~SimService() = default;

void SimService::poll(std::chrono::milliseconds timeout) {
  // Sleep until a reader has data: a 2 ms polling slice held up every oracle query and every
  // step's image request (the base waits on those) by a millisecond on average.
  io_->wakeup.dispatch(timeout);
  // Actions first: the last action of an episode may arrive just before the next spec. The
  // step's recalls came before its action.
  on_oracle();
  on_frame_requests();
  on_recalls();
  on_action();
  on_spec();
  on_oracle();
  if (episode_ && std::chrono::steady_clock::now() - last_publish_ > std::chrono::duration<double>(settings_.republish_s)) {
    // Nobody answered: a subscriber may have joined late (sensor topics are volatile).
    republish_step();
  }
}

const building::Building* SimService::building_for(const std::string& name_or_path, std::string& error) {
  std::string path = name_or_path;
  if (!std::filesystem::exists(path)) {
    // A built-in set's building name: <cache_dir>/<set>/<name>.json.
    std::error_code ec;
    for (const auto& dir : std::filesystem::directory_iterator(settings_.cache_dir, ec)) {
      const auto candidate = dir.path() / (name_or_path + ".json");
      if (std::filesystem::exists(candidate)) path = candidate.string();
    }
  }
  auto it = buildings_.find(path);
  if (it != buildings_.end()) return it->second.get();
  auto loaded = building::load_building(path);
  if (!loaded) {
    error = loaded.error();
    return nullptr;
  }
  auto& slot = buildings_[path];
  slot = std::make_unique<building::Building>(std::move(*loaded));
  renderers_[path] = std::make_unique<Renderer>(*slot, settings_.camera);
  return slot.get();
}

void SimService::on_spec() {
  for (auto& received : io_->specs.take_all()) {
    const fsnav_msg_EpisodeSpec& spec = *received.data;
    const std::string id = spec.episode_id;
    const std::string run_and_id = std::string(spec.run_id) + "/" + id;  // a later run may replay an episode id
    if (done_.count(run_and_id)) continue;
    if (episode_) spdlog::warn("episode {} abandoned at step {}: spec for {} arrived", episode_->setup().episode_id, episode_->step(), id);
    io_->forget_step();
    episode_.reset();
    std::string error;
    const building::Building* building = building_for(spec.building, error);
    EpisodeSetup setup{id, spec.goal_category, spec.floor, spec.start.x, spec.start.y, spec.start.yaw,
                       spec.max_steps > 0 ? spec.max_steps : 500, spec.seed, SuccessRule::HabitatViewPoint};
    done_.insert(run_and_id);
    run_id_ = spec.run_id, arm_ = spec.arm;
    if (spec.success_rule == fsnav_msg_SUCCESS_SEMEXP_FOOTPRINT) {
      setup.success_rule = SuccessRule::SemexpFootprint;
    } else if (spec.success_rule != fsnav_msg_SUCCESS_HABITAT_VIEW_POINT) {
      error = "success_rule " + std::to_string(static_cast<int>(spec.success_rule)) + " is not a SuccessRule";
      building = nullptr;
    }
    if (building) {
      auto started = Episode::start(*building, *renderers_[building->json_path], perception_, setup);
      if (started) episode_ = std::move(*started);
      if (episode_) recall_audit_.start(id);
      else error = started.error();
    }
    if (!episode_) {
      // The episode cannot run: say why, and publish a result so that the evaluator moves on.
      spdlog::error("episode {} rejected: {}", id, error);
      dds::Sample<fsnav_msg_EpisodeResult> result;
      dds::assign(result->episode_id, id);
      dds::assign(result->run_id, run_id_);
      dds::assign(result->arm, arm_);
      result->geodesic_m = -1;  // marks "could not start"
      result->failure_class = fsnav_msg_FAILURE_NONE;
      result->success_rule = spec.success_rule;
      result->dts_m = -1;
      result->end_pose = spec.start;
      result->end_floor = spec.floor;
      result->goal_distance_m = -1;
      io_->results.write(result);
      continue;
    }
    sim_time_s_ = 0, think_s_ = 0;
    io_->last_counters = fsnav_msg_EpisodeCounters{};
    episode_wall_start_ = std::chrono::steady_clock::now();
    spdlog::info("episode {} started: {} goal {} floor {} geodesic {:.2f} m", id, building->name, setup.goal_category,
                 setup.floor, episode_->geodesic_m());
    publish_step();
  }
}

void SimService::publish_step() {
  // With images on request a step's colour is shaded only when one is asked for.
  const StepView& view = episode_->observe(settings_.rgb_on_request ? ColourPass::Deferred : ColourPass::Now);
  const AgentState& a = episode_->agent();
  const std::string& id = episode_->setup().episode_id;
  const CameraParams& cam = settings_.camera;
  // Above the plane of the floor the robot is on: on a ramp that is not the mounting height.
  const double camera_above_floor = cam.height_m + a.z - episode_->building().floor(a.floor)->elevation_m;
  dds::Sample<fsnav_msg_Observation> obs;
  dds::assign(obs->episode_id, id);
  obs->step = episode_->step();
  obs->sim_time_s = sim_time_s_;
  obs->pose = fsnav_msg_OdomPose{a.x, a.y, a.z, a.yaw};
  obs->floor = a.floor;
  obs->collisions = static_cast<uint32_t>(a.collisions);
  obs->camera = fsnav_msg_CameraInfo{static_cast<uint16_t>(cam.width), static_cast<uint16_t>(cam.height),
                                     static_cast<float>(cam.fx()), static_cast<float>(cam.fx()), static_cast<float>(cam.cx()),
                                     static_cast<float>(cam.cy()), static_cast<float>(cam.hfov_rad),
                                     static_cast<float>(cam.min_depth_m), static_cast<float>(cam.max_depth_m),
                                     static_cast<float>(camera_above_floor), static_cast<float>(a.tilt)};
  // The images are borrowed, not copied (about 680 KB a step, and dds_alloc zeroes what it
  // allocates): the frame and the encoder's buffer stay unchanged until the next observe(),
  // and the sample is written now or re-sent by republish_step before then.
  obs->rgb_encoding = settings_.rgb_on_request ? fsnav_msg_IMAGE_ON_REQUEST  // on_frame_requests sends it
                                               : borrow_rgb(obs->rgb, view.frame.rgb, settings_, io_->jpeg);
  dds::borrow_sequence(obs->depth_mm, view.frame.depth_mm.data(), view.frame.depth_mm.size());
  dds::Sample<fsnav_msg_PerceptionFrame> frame;
  dds::assign(frame->episode_id, id);
  frame->step = episode_->step();
  const auto& p = view.perception;
  dds::resize_sequence(frame->detections, p.detections.size());
  for (size_t i = 0; i < p.detections.size(); ++i) {
    const SimDetection& d = p.detections[i];
    auto& out = frame->detections._buffer[i];
    dds::assign(out.category, d.category);
    out.score = d.score;
    // On the wire boxes are half-open [x0, x1) × [y0, y1) (what the base reads); ours are inclusive.
    out.box = fsnav_msg_BoundingBox{static_cast<int16_t>(d.x0), static_cast<int16_t>(d.y0), static_cast<int16_t>(d.x1 + 1),
                                    static_cast<int16_t>(d.y1 + 1)};
    out.median_depth_m = d.median_depth_m;
    dds::assign_sequence(out.mask_runs, d.mask_runs);  // within the IDL bound: the segmenter drops longer masks
  }
  frame->image_text_score = p.image_text_score;
  const size_t rooms = std::min<size_t>(p.room_probabilities.size(), 16);
  dds::resize_sequence(frame->room_probabilities, rooms);
  for (size_t i = 0; i < rooms; ++i) {
    dds::assign(frame->room_probabilities._buffer[i].room_type, p.room_probabilities[i].first);
    frame->room_probabilities._buffer[i].probability = p.room_probabilities[i].second;
  }
  frame->compute_ms = p.compute_ms;
  publish_clock();
  io_->perception.write(frame);
  io_->observations.write(obs);
  io_->last_frame = std::move(frame);
  io_->last_observation = std::move(obs);
  io_->last_view = &view;
  last_publish_ = std::chrono::steady_clock::now();
}

// The same samples again, not a new observe(): that would draw the perception noise of the
// step a second time and shift the episode's random stream by how often wall time ran out.
void SimService::republish_step() {
  if (!io_->last_observation || !io_->last_frame) return;
  publish_clock();
  io_->perception.write(*io_->last_frame);
  io_->observations.write(*io_->last_observation);
  last_publish_ = std::chrono::steady_clock::now();
}

// The current step's image, encoded as the observation would have carried it; the same pixels
// whenever it is asked for, since the render is kept until the step's action comes.
void SimService::on_frame_requests() {
  for (auto& received : io_->frames.take_requests()) {
    const fsnav_msg_FrameRequest& request = *received.data;
    dds::Sample<fsnav_msg_FrameReply> reply;
    dds::assign(reply->episode_id, request.episode_id);
    reply->step = request.step;
    reply->rgb_encoding = settings_.rgb_jpeg ? fsnav_msg_IMAGE_JPEG : fsnav_msg_IMAGE_RGB8;  // as it would be sent
    if (!episode_ || !io_->last_view) {
      dds::assign(reply->error, "no episode is running");
    } else if (episode_->setup().episode_id != request.episode_id || request.step != episode_->step()) {
      dds::assign(reply->error, fmt::format("episode {} step {} is not current (current: {} step {})",
                                            request.episode_id, request.step, episode_->setup().episode_id,
                                            episode_->step()));
    } else if (const auto rgb = episode_->step_rgb(); !rgb) {
      dds::assign(reply->error, rgb.error());
    } else {
      reply->rgb_encoding = borrow_rgb(reply->rgb, **rgb, settings_, io_->frame_jpeg);  // written at once
    }
    io_->frames.reply(request, *reply);
  }
}

void SimService::publish_clock() {
  dds::Sample<fsnav_msg_Clock> clock;
  clock->sim_time_s = sim_time_s_;
  clock->real_time = settings_.real_time;
  io_->clock.write(clock);
}

void SimService::on_action() {
  for (auto& received : io_->actions.take_all()) {
    const fsnav_msg_Action& action = *received.data;
    if (!episode_ || episode_->setup().episode_id != action.episode_id || action.step != episode_->step()) {
      ++ignored_actions_;
      spdlog::debug("ignored action for {} step {} (running {} step {})", action.episode_id, action.step,
                    episode_ ? episode_->setup().episode_id : "none", episode_ ? episode_->step() : -1);
      continue;
    }
    if (action.kind < fsnav_msg_ACTION_STOP || action.kind > fsnav_msg_ACTION_LOOK_DOWN) {
      ++ignored_actions_;
      spdlog::warn("ignored action of unknown kind {} for {} step {}", static_cast<int>(action.kind), action.episode_id, action.step);
      continue;
    }
    io_->last_counters = action.counters;
    const double think_delta = std::max(0.0, action.counters.think_s - think_s_);
    think_s_ = std::max(think_s_, action.counters.think_s);
    const double compute_s = perception_.params().compute.frame_ms() / 1000.0;
    episode_->apply(static_cast<Action>(action.kind), static_cast<StopReason>(std::clamp<int>(action.stop_reason, 0, 2)));
    if (settings_.real_time) {
      std::this_thread::sleep_for(std::chrono::duration<double>(compute_s + settings_.actuation_s));
      sim_time_s_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - episode_wall_start_).count();
    } else {
      sim_time_s_ += compute_s + settings_.actuation_s + think_delta;
    }
    if (episode_->finished()) {
      finish();
      return;
    }
    publish_step();
  }
}

void SimService::finish() {
  const EpisodeScore score = episode_->score();
  dds::Sample<fsnav_msg_EpisodeResult> result;
  dds::assign(result->episode_id, episode_->setup().episode_id);
  result->step = score.steps;
  dds::assign(result->run_id, run_id_);
  dds::assign(result->arm, arm_);
  result->success = score.success;
  result->spl = score.spl;
  result->steps = score.steps;
  result->path_length_m = score.path_length_m;
  result->geodesic_m = score.geodesic_m;
  result->failure_class = static_cast<fsnav_msg_FailureClass>(score.failure);
  result->counters = io_->last_counters;
  result->success_rule = static_cast<fsnav_msg_SuccessRule>(episode_->setup().success_rule);
  // The robot ended where it walked from the start, so the distance is finite; -1 would
  // tell the evaluator the sim lost track of it.
  result->dts_m = std::isfinite(score.dts_m) ? score.dts_m : -1;
  result->end_pose = fsnav_msg_OdomPose{score.end_x, score.end_y, 0.0, score.end_yaw};
  result->end_floor = score.end_floor;
  result->goal_distance_m = std::isfinite(score.goal_distance_m) ? score.goal_distance_m : -1;
  on_recalls();
  result->recalls = recall_audit_.counts();
  io_->results.write(result);
  ++finished_episodes_;
  spdlog::info(
      "episode {} ended: success {} ({}) spl {:.3f} steps {} path {:.2f} m geodesic {:.2f} m dts {:.2f} m goal box "
      "{:.2f} m failure {} ignored actions {}",
      episode_->setup().episode_id, score.success, to_string(episode_->setup().success_rule), score.spl, score.steps,
      score.path_length_m, score.geodesic_m, score.dts_m, score.goal_distance_m, to_string(score.failure),
      ignored_actions_);
  io_->forget_step();
  episode_.reset();
}

void SimService::on_recalls() {
  for (const auto& q : io_->memory_queries.take_all()) recall_audit_.on_query(*q.data);
  for (const auto& r : io_->memory_replies.take_all())
    if (episode_) recall_audit_.on_reply(*r.data, episode_->building());
}

void SimService::on_oracle() {
  for (auto& received : io_->oracle.take_requests()) {
    const fsnav_msg_OracleQuery& q = *received.data;
    OracleAnswer answer;
    if (!episode_ || episode_->setup().episode_id != q.episode_id) {
      answer = {false, std::string("{\"error\": \"episode ") + q.episode_id + " is not running\"}"};
    } else if (q.kind < fsnav_msg_ORACLE_BEHIND_FRONTIER || q.kind > fsnav_msg_ORACLE_LINE_OF_SIGHT) {
      answer = {false, "{\"error\": \"unknown oracle kind\"}"};
    } else {
      OracleQuestion question{q.kind, q.floor, q.pose.x, q.pose.y, q.pose.yaw,
                              q.from_x, q.from_y, q.category, {}};
      for (const auto& t : dds::items(q.targets)) question.targets.emplace_back(t.x, t.y);
      answer = answer_oracle(*episode_, question);
    }
    dds::Sample<fsnav_msg_OracleReply> reply;
    dds::assign(reply->episode_id, q.episode_id);
    reply->step = q.step;
    reply->ok = answer.ok;
    dds::assign(reply->answer_json, answer.json);
    io_->oracle.reply(q, *reply);
  }
}

}  // namespace fsnav::sim_bridge
