// fsnav-map --3d: the perspective view of an episode's map3d.bt, and a .bt that is not a whole
// OcTree refused with its reason. OctoMap's own bt2vrml reads the map of a 2-floor episode.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "fsnav/map/cli.hpp"
#include "fsnav/map/render.hpp"
#include "fsnav/map/render3d.hpp"
#include "fsnav/common/process.hpp"
#include "sample_log.hpp"
#include "memory/rendered_views.hpp"
#include "support/find_program.hpp"
#include "voxel_map/wall_view.hpp"

namespace fsnav::map {
namespace {

namespace fs = std::filesystem;

// Floor `floor` at height 3·floor: a camera at (1, 2) facing +x sees a wall 3.05 m ahead.
void add_floor(voxel_map::VoxelMap& map, int floor) {
  static const fsnav::testing::WallDepth wall;
  static const std::vector<uint16_t> depth = wall.at(3.05);
  map.insert(wall.view(voxel_map::Point3{1.0, 2.0, 3.0 * floor + 0.88}, depth));
}

struct Map3dFixture : ::testing::Test {
  fsnav::testing::TempDir tmp;
  std::string dir;
  void SetUp() override {
    auto written = episode_log::write_episode_log(testing::sample_log(), tmp.str());
    ASSERT_TRUE(written) << written.error();
    dir = *written;
    voxel_map::VoxelMap map(voxel_map::MapSettings{0.1, 5.0});
    add_floor(map, 0);
    write_bt(map.to_bt());
  }
  void write_bt(const std::string& bytes) const {
    std::ofstream(fs::path(dir) / episode_log::kMap3dFile, std::ios::binary) << bytes;
  }
  int run(const std::vector<std::string>& args, std::string* err_text = nullptr) const {
    std::ostringstream out, err;
    const int code = run_map_cli(args, out, err);
    if (err_text) *err_text = err.str();
    return code;
  }
};

TEST_F(Map3dFixture, DrawsTheVoxelsAndTheTrajectory) {
  const std::string png = tmp.file("m3d.png");
  std::string err;
  const std::string copy = tmp.file("copy.bt");
  ASSERT_EQ(run({dir, "--3d", "--out", png, "--bt-out", copy}, &err), 0) << err;
  EXPECT_EQ(read_file(copy).value(), read_file((fs::path(dir) / episode_log::kMap3dFile).string()).value())
      << "--bt-out copies the .bt drawn";
  const auto bytes = read_file(png);
  ASSERT_TRUE(bytes);
  const auto image = decode_image(*bytes);
  ASSERT_TRUE(image) << image.error();
  EXPECT_EQ(image->width, 1200);
  size_t trajectory = 0, coloured = 0;
  for (int r = 0; r < image->height; ++r) {
    for (int c = 0; c < image->width; ++c) {
      const uint8_t* p = image->at(r, c);
      if (p[0] == kTrajectoryColour[0] && p[1] == kTrajectoryColour[1] && p[2] == kTrajectoryColour[2]) ++trajectory;
      if (std::max({p[0], p[1], p[2]}) - std::min({p[0], p[1], p[2]}) > 60) ++coloured;
    }
  }
  EXPECT_GT(trajectory, 50u) << "the trajectory line";
  EXPECT_GT(coloured, 5000u) << "the wall's voxels";
}

TEST_F(Map3dFixture, ACorruptOrTruncatedBtIsRefusedWithTheReason) {
  const std::string png = tmp.file("bad.png");
  const std::string whole = [] {
    voxel_map::VoxelMap map(voxel_map::MapSettings{0.1, 5.0});
    add_floor(map, 0);
    return map.to_bt();
  }();
  std::string err;
  write_bt(whole.substr(0, whole.size() - 11));
  EXPECT_EQ(run({dir, "--3d", "--out", png}, &err), 1);
  EXPECT_NE(err.find("refused: truncated"), std::string::npos) << err;
  write_bt("GIF89a not a map");
  EXPECT_EQ(run({dir, "--3d", "--out", png}, &err), 1);
  EXPECT_NE(err.find("refused: not an OctoMap binary file"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(png));
  fs::remove(fs::path(dir) / episode_log::kMap3dFile);
  EXPECT_EQ(run({dir, "--3d", "--out", png}, &err), 1);
  EXPECT_NE(err.find("map3d.bt"), std::string::npos) << err;
  EXPECT_EQ(run({dir, "--bt", "x.bt", "--out", png}, &err), 2) << "--bt without --3d";
  EXPECT_EQ(run({dir, "--bt-out", "x.bt", "--out", png}, &err), 2) << "--bt-out without --3d";
}

TEST(Map3dFloors, TheTrajectoryGivesEachFloorItsMedianHeight) {
  std::vector<episode_log::LoggedPose> poses;
  for (double z : {0.0, 0.0, 1.4, 0.0}) poses.push_back(episode_log::LoggedPose{0, 0, 0, 0, 0, "", "", z});
  for (double z : {3.0, 3.0, 2.0}) poses.push_back(episode_log::LoggedPose{0, 1, 0, 0, 0, "", "", z});
  const auto floors = floor_heights(poses);
  ASSERT_EQ(floors.size(), 2u);
  EXPECT_DOUBLE_EQ(floors[0].second, 0.0) << "a pose on the stairs does not move the floor";
  EXPECT_DOUBLE_EQ(floors[1].second, 3.0);
}

// OctoMap's own tools read what we write: bt2vrml (octomap-tools, which scripts/setup installs:
// not skipped) converts the map the memory builds of a 2-floor episode, the simulator's 2-floor
// building seen from both floors and down its stairwell.
TEST(Map3dInterop, Bt2vrmlReadsTheMapOfATwoFloorEpisode) {
  const std::string bt2vrml = fsnav::testing::find_program("bt2vrml");
  ASSERT_FALSE(bt2vrml.empty()) << "bt2vrml (octomap-tools) is not on PATH: scripts/setup installs it";
  sim_bridge::GeneratorParams params;
  params.name = "bt2vrml";
  params.seed = 7;
  params.floors = 2;
  const building::Building b = sim_bridge::generate_building(params);
  std::vector<fsnav::testing::RenderedView> views = fsnav::testing::render_views(b, 80, 60, 60, 3);
  for (auto& v : fsnav::testing::views_over_stair(b, b.stairs.at(0), 80, 60)) views.push_back(std::move(v));
  memory_store::MemoryConfig config = memory_store::fixtures::small_config();  // the shipped 0.2 m voxels
  memory_store::CoordinateMemory memory(config);
  for (size_t i = 0; i < views.size(); ++i) {
    const auto id = static_cast<memory_store::KeyframeId>(i + 1);
    ASSERT_FALSE(memory.add_keyframe(fsnav::testing::keyframe_of(views[i], id, true)));
  }
  ASSERT_EQ(memory.floor_summaries(-1).floors.size(), 2u);
  ASSERT_GT(memory.map().known_volume_m3(b.floors[1].elevation_m, 100.0), 1.0) << "the upper floor is in the map";
  fsnav::testing::TempDir tmp;
  const std::string bt = tmp.file("map3d.bt");
  std::ofstream(bt, std::ios::binary) << memory.map().to_bt();
  fsnav::Process convert(fsnav::ProcessSpec{bt2vrml, {bt}, {}, tmp.file("bt2vrml.log"), tmp.file("bt2vrml.log")});
  const auto status = convert.wait(std::chrono::seconds(30));
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 0) << "see " << tmp.file("bt2vrml.log");
  const auto wrl = read_file(bt + ".wrl");
  ASSERT_TRUE(wrl) << "bt2vrml writes <file>.wrl";
  EXPECT_NE(std::string(wrl->begin(), wrl->end()).find("#VRML"), std::string::npos);
}

}  // namespace
}  // namespace fsnav::map
