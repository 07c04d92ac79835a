// The episode log: the format round trip, the recorder on a closed-loop episode, and where
// the base puts the logs.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "reactive/synthetic_world.hpp"
#include "fsnav/reactive_base/config.hpp"
#include "fsnav/reactive_base/episode_recorder.hpp"
#include "sample_log.hpp"

namespace fsnav::reactive_base {
namespace {

using namespace fsnav::episode_log;
using map::testing::sample_log;
using map::testing::TempDir;
namespace fs = std::filesystem;

ReactiveConfig base_config() {
  return load_reactive_config(Config::load(std::string(FSNAV_SOURCE_DIR) + "/config/reactive_base.yaml"));
}

TEST(EpisodeLog, DirnameKeepsOnlySafeCharacters) {
  EXPECT_EQ(episode_log_dirname("full/hm3d-like:12"), "full_hm3d-like_12");
  EXPECT_EQ(episode_log_dirname("a.b_c-1"), "a.b_c-1");
  EXPECT_EQ(episode_log_dirname(".."), "_..");
  EXPECT_EQ(episode_log_dirname(""), "_");
}

TEST(EpisodeLog, HandMadeLogRoundTrips) {
  TempDir tmp("roundtrip");
  const EpisodeLog log = sample_log();
  const auto dir = write_episode_log(log, tmp.path().string());
  ASSERT_TRUE(dir) << dir.error();
  EXPECT_EQ(fs::path(*dir).filename(), "reactive_only_sample_7");
  const auto back = read_episode_log(*dir);
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(back->episode_id, log.episode_id);
  EXPECT_EQ(back->arm, log.arm);
  EXPECT_EQ(back->goal_category, "chair");
  EXPECT_EQ(back->stop_reason, "no_frontier");
  EXPECT_EQ(back->end, "stop");
  EXPECT_EQ(back->calls, 3u);
  EXPECT_EQ(back->room_types, log.room_types);
  ASSERT_EQ(back->trajectory.size(), log.trajectory.size());
  EXPECT_DOUBLE_EQ(back->trajectory.back().x, 4.0);
  EXPECT_EQ(back->trajectory.back().action, "MOVE_FORWARD");
  ASSERT_EQ(back->triggers.size(), 1u);
  EXPECT_EQ(back->triggers[0].kind, "contact_stall");
  EXPECT_EQ(back->triggers[0].step, 6);
  EXPECT_EQ(back->keyframes.size(), 2u);
  EXPECT_EQ(back->candidates.size(), 1u);
  ASSERT_EQ(back->floors.size(), 1u);
  const FloorLog& f = back->floors[0];
  const FloorLog& original = log.floors[0];
  EXPECT_EQ(f.occupancy.rows, 80);
  EXPECT_EQ(f.occupancy.cols, 100);
  EXPECT_EQ(f.occupancy.cells, original.occupancy.cells);
  EXPECT_EQ(f.rooms.cells, original.rooms.cells);
  EXPECT_DOUBLE_EQ(f.rooms.grid.resolution, 0.4);
  ASSERT_EQ(f.value.cells.size(), original.value.cells.size());
  for (size_t i = 0; i < f.value.cells.size(); ++i) {
    if (original.value.cells[i] < 0) {
      ASSERT_EQ(f.value.cells[i], kUnseenValue) << "cell " << i;
    } else {
      ASSERT_NEAR(f.value.cells[i], original.value.cells[i], 1.0 / 65534) << "cell " << i;
    }
  }
  ASSERT_EQ(f.frontiers.size(), 1u);
  EXPECT_EQ(f.frontiers[0].id, 4u);
  ASSERT_EQ(f.goal_instances.size(), 1u);
  EXPECT_EQ(f.goal_instances[0].footprint.size(), 4u);
  EXPECT_FALSE(f.goal_instances[0].confirmed);
}

// The two-room world of tests/reactive: the chair is behind the door in the right room.
TEST(EpisodeRecorder, LogsAClosedLoopEpisodeAsTheBaseSawIt) {
  using testing::Box;
  testing::SyntheticWorld world(8.0);
  world.add_box(Box{4.0, 0.0, 4.1, 3.2, 2.5});
  world.add_box(Box{4.0, 4.2, 4.1, 8.0, 2.5});
  world.set_goal("chair", Box{6.4, 1.0, 6.9, 1.5, 0.8});
  const ReactiveConfig config = base_config();
  EpisodeContext context;
  context.episode_id = "reactive_only/two-rooms:0";
  context.goal_category = "chair";
  ReactiveBase base(config, context);
  EpisodeRecorder recorder(EpisodeLogHeader{context.episode_id, "reactive_only", "two_rooms.json", "chair"},
                           config.memory.semantic_block);
  const CameraModel camera = testing::test_camera();
  const std::vector<uint8_t> rgb = testing::grey_jpeg(160, 120);
  Pose3 pose{1.5, 5.0, 0, 0};
  uint64_t collisions = 0;
  std::vector<uint16_t> depth;
  Decision d;
  for (long step = 0; step < 400; ++step) {
    StepInput in = world.step_input(camera, pose, step, collisions, rgb, depth);
    const bool left_room = pose.x < 4.0;
    in.room_probabilities = {{"kitchen", left_room ? 0.8f : 0.1f}, {"bedroom", left_room ? 0.2f : 0.9f}};
    recorder.record(step, base.perceive(in));
    d = base.decide();
    recorder.record(d);
    if (d.action == ActionKind::Stop) break;
    world.apply(d.action, pose, collisions);
  }
  ASSERT_EQ(d.action, ActionKind::Stop);
  const EpisodeLog log = recorder.finish(base, "stop");
  EXPECT_EQ(log.stop_reason, "goal_reached");
  EXPECT_EQ(log.end, "stop");
  EXPECT_EQ(log.steps, static_cast<long>(log.trajectory.size()));
  EXPECT_EQ(log.trajectory.back().action, "STOP");
  EXPECT_NEAR(log.trajectory.back().x, pose.x, 1e-9);
  EXPECT_FALSE(log.keyframes.empty());
  ASSERT_EQ(log.floors.size(), 1u);
  const FloorLog& f = log.floors[0];

  // Cropped, but cell for cell what the base mapped.
  const FloorState& mapped = *base.floor(0);
  EXPECT_LT(f.occupancy.rows, mapped.occupancy.rows());
  int obstacles = 0, free = 0;
  for (int r = 0; r < f.occupancy.rows; r += 3) {
    for (int c = 0; c < f.occupancy.cols; c += 3) {
      const auto centre = f.occupancy.grid.cell_center(Cell{r, c});
      const Cell full = mapped.occupancy.transform().world_to_cell(centre.x(), centre.y());
      ASSERT_EQ(static_cast<int>(f.occupancy.at(r, c)), static_cast<int>(mapped.occupancy.state(full)));
      obstacles += f.occupancy.at(r, c) == MapCell::Obstacle;
      free += f.occupancy.at(r, c) == MapCell::Free;
    }
  }
  EXPECT_GT(obstacles, 50);
  EXPECT_GT(free, 500);
  const Cell wall = f.occupancy.grid.world_to_cell(4.05, 1.5);
  EXPECT_EQ(f.occupancy.at(wall.row, wall.col), MapCell::Obstacle);

  // The confirmed chair instance is at the chair.
  ASSERT_FALSE(f.goal_instances.empty());
  const auto chair = std::find_if(f.goal_instances.begin(), f.goal_instances.end(),
                                  [](const LoggedInstance& i) { return i.confirmed; });
  ASSERT_NE(chair, f.goal_instances.end());
  EXPECT_NEAR(chair->x, 6.65, 0.5);
  EXPECT_NEAR(chair->y, 1.25, 0.5);

  // Room tints follow the room probabilities: kitchen at the start, bedroom by the chair.
  ASSERT_EQ(log.room_types, (std::vector<std::string>{"kitchen", "bedroom"}));
  ASSERT_FALSE(f.rooms.empty());
  const auto room_at = [&](double x, double y) {
    const Cell c = f.rooms.grid.world_to_cell(x, y);
    return f.rooms.at(c.row, c.col);
  };
  EXPECT_EQ(room_at(2.5, 5.0), 1);
  EXPECT_EQ(room_at(6.0, 2.0), 2);

  // And it survives the disk.
  TempDir tmp("recorder");
  const auto dir = write_episode_log(log, tmp.path().string());
  ASSERT_TRUE(dir) << dir.error();
  const auto back = read_episode_log(*dir);
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(back->floors[0].occupancy.cells, f.occupancy.cells);
  EXPECT_EQ(back->floors[0].rooms.cells, f.rooms.cells);
  EXPECT_EQ(back->trajectory.size(), log.trajectory.size());
  EXPECT_EQ(back->building, "two_rooms.json");
}

TEST(EpisodeLogDir, RelativeDirIsUnderTheServiceLogDir) {
  TempDir tmp("config");
  const Config file = Config::parse("{}", "reactive_base.yaml");
  const std::string logs = (tmp.path() / "logs").string();
  EXPECT_EQ(prepare_episode_log_dir(file, EpisodeLogConfig{"episodes"}, std::nullopt, logs),
            (fs::path(logs) / "episodes").string());
  EXPECT_TRUE(fs::is_directory(fs::path(logs) / "episodes"));
  EXPECT_EQ(prepare_episode_log_dir(file, EpisodeLogConfig{"episodes"}, std::nullopt, ""), "");
  EXPECT_EQ(prepare_episode_log_dir(file, EpisodeLogConfig{""}, std::nullopt, logs), "");
  const std::string flag = (tmp.path() / "by-flag").string();
  EXPECT_EQ(prepare_episode_log_dir(file, EpisodeLogConfig{""}, flag, logs), flag);
  EXPECT_EQ(prepare_episode_log_dir(file, EpisodeLogConfig{"episodes"}, std::string(), logs), "");
}

TEST(EpisodeLogDir, UncreatableDirNamesTheKey) {
  TempDir tmp("config-bad");
  const fs::path blocker = tmp.path() / "a-file";
  std::ofstream(blocker) << "x";
  const Config file = Config::parse("{}", "reactive_base.yaml");
  const std::string bad = (blocker / "episodes").string();
  try {
    prepare_episode_log_dir(file, EpisodeLogConfig{bad}, std::nullopt, "");
    FAIL() << "accepted a directory under a file";
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("episode_log.dir"), std::string::npos) << what;
    EXPECT_NE(what.find("reactive_base.yaml"), std::string::npos) << what;
  }
  EXPECT_THROW(prepare_episode_log_dir(file, EpisodeLogConfig{""}, bad, ""), ConfigError);
}

TEST(EpisodeLogDir, ConfigKeyIsRequiredAndChecked) {
  std::ifstream in(std::string(FSNAV_SOURCE_DIR) + "/config/reactive_base.yaml");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t at = text.find("  dir: episodes");
  ASSERT_NE(at, std::string::npos);
  const auto error_of = [](const std::string& yaml) {
    try {
      load_reactive_config(Config::parse(yaml, "reactive_base.yaml"));
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  std::string list = text;
  list.replace(at, 15, "  dir: [a, b]");
  EXPECT_NE(error_of(list).find("episode_log.dir"), std::string::npos) << error_of(list);
  std::string typo = text;
  typo.replace(at, 15, "  dri: episodes");
  EXPECT_NE(error_of(typo).find("dri"), std::string::npos) << error_of(typo);
  EXPECT_EQ(base_config().episode_log.dir, "episodes");
}

}  // namespace
}  // namespace fsnav::reactive_base
