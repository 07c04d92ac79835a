// bench_sim: render + perception frames/s at 640×480 and 320×240 in a generated building,
// steps/s of a scripted Episode in process (observe + apply: the per-step cost a stack pays
// the sim, without DDS and JPEG), and steps/s of a scripted episode through the lock-step
// SimService over DDS (sim alone, fast mode, in-process client on its own domain 59); and
// the JPEG encode of a rendered frame, through TurboJPEG (what the sim does) and, as the
// baseline, through OpenCV's imencode with its colour-order conversion (what it did).
#include <benchmark/benchmark.h>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <chrono>
#include <iterator>
#include <memory>
#include <thread>

#include "fsnav/common/dds/reader.hpp"
#include "fsnav/common/dds/writer.hpp"
#include "fsnav/common/jpeg_encoder.hpp"
#include "fsnav/common/topics.hpp"
#include "fsnav/sim_bridge/running_episode.hpp"
#include "fsnav/sim_bridge/episode_sampler.hpp"
#include "fsnav/sim_bridge/generator.hpp"
#include "fsnav/sim_bridge/service.hpp"

using namespace fsnav::sim_bridge;
namespace building = fsnav::building;

namespace {

const building::Building& bench_building() {
  static const building::Building b = [] {
    GeneratorParams g;
    g.name = "bench";
    g.seed = 17;
    g.width_m = 18;
    g.depth_m = 12;
    return generate_building(g);
  }();
  return b;
}

PerceptionParams default_perception() {
  PerceptionParams p;
  p.compute.models = {{"detector", "detector", 20, 2}};
  return p;
}

// The benchmark's arguments are the image width and height.
CameraParams camera_of(const benchmark::State& state) {
  CameraParams camera;
  camera.width = static_cast<int>(state.range(0));
  camera.height = static_cast<int>(state.range(1));
  return camera;
}

void BM_RenderAndPerceive(benchmark::State& state) {
  const building::Building& b = bench_building();
  Renderer renderer(b, camera_of(state));
  Perception perception(default_perception());
  const auto episodes = sample_episodes(b, {"chair", "bed", "sofa"}, 16, 1);
  Rng rng(3), mask_rng(4);
  Frame frame;
  size_t i = 0;
  for (auto _ : state) {
    const auto& e = episodes[i++ % episodes.size()];
    AgentState a;
    a.floor = e.floor, a.x = e.start_x, a.y = e.start_y, a.yaw = e.start_yaw;
    renderer.render(a, frame);
    benchmark::DoNotOptimize(perception.run(frame, b, a, e.goal_category, rng, mask_rng));
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderAndPerceive)->Args({640, 480})->Args({320, 240})->Unit(benchmark::kMillisecond)->UseRealTime();

// Episodes of 100 steps from sampled starts: mostly forward, some turns, the camera tilted
// down and back up now and then (so tilted frames are part of the mix). The third argument:
// 0 shades every step's colour (rgb_delivery: every_step); n > 0 defers it and asks for the
// image of one step in n (on_request: the base asks for about one in four, its keyframes).
void BM_EpisodeStep(benchmark::State& state) {
  const int image_every = static_cast<int>(state.range(2));
  const ColourPass colour_pass = image_every > 0 ? ColourPass::Deferred : ColourPass::Now;
  const building::Building& b = bench_building();
  Renderer renderer(b, camera_of(state));
  Perception perception(default_perception());
  const auto episodes = sample_episodes(b, {"chair", "bed", "sofa"}, 8, 4);
  const Action script[] = {Action::MoveForward, Action::MoveForward, Action::TurnLeft,  Action::MoveForward,
                           Action::LookDown,    Action::MoveForward, Action::LookUp,    Action::TurnRight,
                           Action::MoveForward, Action::TurnLeft};
  size_t episode_index = 0, step = 0;
  std::unique_ptr<Episode> episode;
  for (auto _ : state) {
    if (!episode || episode->finished()) {
      const auto& e = episodes[episode_index++ % episodes.size()];
      auto started = Episode::start(b, renderer, perception,
                                    {e.episode_id, e.goal_category, e.floor, e.start_x, e.start_y, e.start_yaw, 100, 5});
      if (!started) {
        state.SkipWithError(started.error().c_str());
        return;
      }
      episode = std::move(*started);
    }
    benchmark::DoNotOptimize(episode->observe(colour_pass));
    if (image_every > 0 && step % image_every == 0) benchmark::DoNotOptimize(episode->step_rgb());
    episode->apply(script[step++ % std::size(script)]);
  }
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EpisodeStep)
    ->Args({640, 480, 0})
    ->Args({640, 480, 4})
    ->Args({320, 240, 0})
    ->Args({320, 240, 4})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// A level frame from the first sampled start, at the sim's quality (config/sim_bridge.yaml).
fsnav::Image bench_frame(const benchmark::State& state) {
  Renderer renderer(bench_building(), camera_of(state));
  const auto e = sample_episodes(bench_building(), {"chair", "bed", "sofa"}, 1, 1).front();
  AgentState a;
  a.floor = e.floor, a.x = e.start_x, a.y = e.start_y, a.yaw = e.start_yaw;
  return renderer.render(a).rgb;
}
constexpr int kSimJpegQuality = 80;

void BM_JpegTurbo(benchmark::State& state) {
  const fsnav::Image frame = bench_frame(state);
  fsnav::JpegEncoder encoder;
  for (auto _ : state) benchmark::DoNotOptimize(encoder.encode(frame, kSimJpegQuality).data());
}
BENCHMARK(BM_JpegTurbo)->Args({640, 480})->Unit(benchmark::kMillisecond);

void BM_JpegOpenCv(benchmark::State& state) {
  const fsnav::Image frame = bench_frame(state);
  const cv::Mat rgb(frame.height, frame.width, CV_8UC3, const_cast<uint8_t*>(frame.pixels.data()));
  for (auto _ : state) {
    cv::Mat bgr;
    cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
    std::vector<uint8_t> out;
    cv::imencode(".jpg", bgr, out, {cv::IMWRITE_JPEG_QUALITY, kSimJpegQuality});
    benchmark::DoNotOptimize(out.data());
  }
}
BENCHMARK(BM_JpegOpenCv)->Args({640, 480})->Unit(benchmark::kMillisecond);

void BM_ScriptedEpisodeOverDds(benchmark::State& state) {
  using namespace std::chrono_literals;
  const std::string dir = "/tmp/fsnav-bench-sim";
  auto path = building::write_building(bench_building(), dir);
  if (!path) {
    state.SkipWithError(path.error().c_str());
    return;
  }
  const auto episode = sample_episodes(bench_building(), {"chair", "bed", "sofa"}, 1, 2).front();
  fsnav::dds::Participant sim_participant(59, "sim_bridge");
  SimSettings settings;
  settings.camera = camera_of(state);
  settings.cache_dir = dir;
  SimService sim(sim_participant, settings, default_perception());
  fsnav::dds::Participant client(59, "bench");
  fsnav::dds::Writer<fsnav_msg_EpisodeSpec> specs(client, fsnav::topics::kEpisodeSpec);
  fsnav::dds::Writer<fsnav_msg_Action> actions(client, fsnav::topics::kAction);
  fsnav::dds::Reader<fsnav_msg_Observation> observations(client, fsnav::topics::kObservation);
  std::atomic<bool> done{false};
  std::thread sim_thread([&] {
    while (!done) sim.poll(std::chrono::milliseconds(5));
  });
  specs.wait_for_readers(1, 5s);
  actions.wait_for_readers(1, 5s);
  int episode_number = 0;
  long steps = 0;
  for (auto _ : state) {
    const std::string id = "bench:" + std::to_string(episode_number++);
    fsnav::dds::Sample<fsnav_msg_EpisodeSpec> spec;
    fsnav::dds::assign(spec->episode_id, id);
    fsnav::dds::assign(spec->building, *path);
    fsnav::dds::assign(spec->goal_category, episode.goal_category);
    spec->start = fsnav_msg_OdomPose{episode.start_x, episode.start_y, 0, episode.start_yaw};
    spec->max_steps = 100;
    spec->seed = 1;
    specs.write(spec);
    for (int k = 0; k < 100; ++k) {
      bool got = false;
      while (!got) {
        observations.wait(100ms);
        for (auto& r : observations.take_all()) got = got || (id == r.data->episode_id && r.data->step == k);
      }
      fsnav::dds::Sample<fsnav_msg_Action> a;
      fsnav::dds::assign(a->episode_id, id);
      a->step = k;
      a->kind = k % 5 == 4 ? fsnav_msg_ACTION_TURN_LEFT : fsnav_msg_ACTION_MOVE_FORWARD;
      actions.write(a);
      ++steps;
    }
  }
  done = true;
  sim_thread.join();
  state.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_ScriptedEpisodeOverDds)->Args({640, 480})->Args({320, 240})->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
