#pragma once
// The lock-step DDS service (DESIGN.md §3): takes EpisodeSpec, publishes Observation and
// PerceptionFrame for step k, waits for the Action of step k, applies it, publishes k+1;
// ends on STOP or max_steps with an EpisodeResult; publishes the clock; answers the oracle.
#include <chrono>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "fsnav/common/config.hpp"
#include "fsnav/common/dds/participant.hpp"
#include "fsnav/sim_bridge/recall_audit.hpp"
#include "fsnav/sim_bridge/running_episode.hpp"

namespace fsnav::sim_bridge {

struct SimSettings {
  bool real_time = false;
  double actuation_s = 0.25;
  CameraParams camera;
  bool rgb_jpeg = true;
  int jpeg_quality = 80;
  // The colour image only in reply to a FrameRequest for the current step (IMAGE_ON_REQUEST),
  // not in every observation: most steps' images are never read (docs/sim.md).
  bool rgb_on_request = false;
  std::string cache_dir;
  double republish_s = 1.0;
};

// Reads config/sim_bridge.yaml; throws ConfigError naming key, value and what is allowed.
SimSettings load_sim_settings(const Config& config);

class SimService {
 public:
  SimService(dds::Participant& participant, SimSettings settings, PerceptionParams perception);
  ~SimService();
  SimService(const SimService&) = delete;
  SimService& operator=(const SimService&) = delete;

  // Handles whatever arrived (specs, actions, oracle queries), waiting at most `timeout`.
  void poll(std::chrono::milliseconds timeout);

  // Counters for logs and tests.
  unsigned long ignored_actions() const { return ignored_actions_; }
  unsigned long finished_episodes() const { return finished_episodes_; }
  bool running() const { return static_cast<bool>(episode_); }

 private:
  struct Io;
  void on_spec();
  void on_action();
  void on_oracle();
  void on_frame_requests();
  void on_recalls();
  void publish_step();
  void republish_step();
  void publish_clock();
  void finish();
  const building::Building* building_for(const std::string& name_or_path, std::string& error);

  SimSettings settings_;
  Perception perception_;
  std::unique_ptr<Io> io_;
  RecallAudit recall_audit_;
  std::map<std::string, std::unique_ptr<building::Building>> buildings_;  // loaded once, by path
  std::map<std::string, std::unique_ptr<Renderer>> renderers_;
  std::unique_ptr<Episode> episode_;
  std::string run_id_, arm_;
  std::set<std::string> done_;  // "<run_id>/<episode_id>" already run (specs are replayed to late joiners)
  double sim_time_s_ = 0;
  double think_s_ = 0;
  std::chrono::steady_clock::time_point episode_wall_start_, last_publish_;
  unsigned long ignored_actions_ = 0;
  unsigned long finished_episodes_ = 0;
};

}  // namespace fsnav::sim_bridge
