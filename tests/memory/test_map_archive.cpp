// MapArchive: an episode's 3-D map lands in its episode log as map3d.bt and reads back whole;
// MemoryService says when a spec leaves the episode it holds (the moment the map is saved).
#include <gtest/gtest.h>

#include <filesystem>

#include "dds_builders.hpp"
#include "fsnav/episode_log/episode_log.hpp"
#include "fsnav/memory_store/map_archive.hpp"
#include "fsnav/memory_store/memory_service.hpp"
#include "support/temp_dir.hpp"

namespace {

using namespace fsnav;
using namespace fsnav::memory_store;

TEST(MapArchive, SavesTheMapIntoTheEpisodesLogDirectory) {
  fsnav::testing::TempDir tmp;
  CoordinateMemory memory(fixtures::small_config());
  ASSERT_FALSE(memory.add_keyframe(fixtures::facing_wall(fixtures::keyframe(1, 0, 1.0, 5.0, 0.0), 2.05)));
  const MapArchive archive(tmp.str());
  const auto saved = archive.save("full/hm3d:12", memory.map());
  ASSERT_TRUE(saved) << saved.error();
  EXPECT_EQ(*saved, (tmp.path() / episode_log::episode_log_dirname("full/hm3d:12") / "map3d.bt").string());
  const auto bytes = read_file(*saved);
  ASSERT_TRUE(bytes);
  const auto loaded = voxel_map::VoxelMap::from_bt(std::string(bytes->begin(), bytes->end()));
  ASSERT_TRUE(loaded) << loaded.error();
  EXPECT_EQ(loaded->occupied_voxels().size(), memory.map().occupied_voxels().size());
  EXPECT_FALSE(std::filesystem::exists(*saved + ".partial")) << "the temporary is renamed into place";
}

TEST(MapArchive, AnUnwritableRootIsAnErrorNamingTheDirectory) {
  fsnav::testing::TempDir tmp;
  write_file(tmp.file("a-file"), {'x'});
  const auto saved = MapArchive(tmp.file("a-file")).save("ep", voxel_map::VoxelMap(voxel_map::MapSettings{}));
  ASSERT_FALSE(saved);
  EXPECT_NE(saved.error().find("a-file"), std::string::npos) << saved.error();
  EXPECT_FALSE(MapArchive("").enabled());
}

TEST(MapArchive, TheServiceLeavesAnEpisodeOnlyForAnotherOne) {
  MemoryService service{fixtures::small_config()};
  EXPECT_FALSE(service.leaves_episode(*fixtures::episode_sample("ep-1"))) << "no episode held yet";
  service.on_episode(*fixtures::episode_sample("ep-1"));
  EXPECT_FALSE(service.leaves_episode(*fixtures::episode_sample("ep-1")));
  EXPECT_TRUE(service.leaves_episode(*fixtures::episode_sample("ep-2")));
}

}  // namespace
