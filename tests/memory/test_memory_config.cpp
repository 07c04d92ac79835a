// config/memory_store.yaml loads, and a wrong value stops with the key, value and what is allowed.
#include <gtest/gtest.h>

#include "fsnav/common/image.hpp"
#include "fsnav/memory_store/memory_config.hpp"

namespace {

using namespace fsnav;
using namespace fsnav::memory_store;

std::string error_of(const std::string& yaml) {
  try {
    load_memory_config(Config::parse(yaml, "memory_store.yaml"));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

std::string shipped_with(const std::string& from, const std::string& to) {
  auto text = read_file(std::string(FSNAV_SOURCE_DIR) + "/config/memory_store.yaml");
  std::string yaml(text->begin(), text->end());
  const auto at = yaml.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return yaml.replace(at, from.size(), to);
}

TEST(MemoryConfig, TheShippedFileLoads) {
  const MemoryConfig c = load_memory_config(Config::load(std::string(FSNAV_SOURCE_DIR) + "/config/memory_store.yaml"));
  EXPECT_EQ(c.grid.coarsening, 8);
  EXPECT_EQ(c.grid.confirm_sightings, 2);
  EXPECT_EQ(c.montage.max_tiles, 8);
  EXPECT_GE(c.object_categories.size(), 27u);
  EXPECT_NE(std::find(c.object_categories.begin(), c.object_categories.end(), "tv_monitor"),
            c.object_categories.end());
}

TEST(MemoryConfig, AWrongValueNamesKeyValueAndAllowed) {
  const std::string e = error_of(shipped_with("max_floors: 8", "max_floors: 12"));
  EXPECT_NE(e.find("keyframes.max_floors"), std::string::npos) << e;
  EXPECT_NE(e.find("12"), std::string::npos) << e;
  EXPECT_NE(e.find("[1, 8]"), std::string::npos) << e;
}

TEST(MemoryConfig, TheMapAndTheOcclusionCheckAreValidated) {
  const MemoryConfig c = load_memory_config(Config::load(std::string(FSNAV_SOURCE_DIR) + "/config/memory_store.yaml"));
  EXPECT_TRUE(c.retrieval.occlusion_check);
  EXPECT_DOUBLE_EQ(c.map3d.resolution_m, 0.2);
  std::string e = error_of(shipped_with("resolution_m: 0.2", "resolution_m: 0"));
  EXPECT_NE(e.find("map3d.resolution_m"), std::string::npos) << e;
  e = error_of(shipped_with("max_range_m: 5.0", "max_range_m: -1"));
  EXPECT_NE(e.find("map3d.max_range_m"), std::string::npos) << e;
  e = error_of(shipped_with("max_depth_m: 10.0", "max_depth_m: 70"));
  EXPECT_NE(e.find("map3d.max_depth_m"), std::string::npos) << e;
  e = error_of(shipped_with("max_depth_width: 80", "max_depth_width: 160"));
  EXPECT_NE(e.find("4800"), std::string::npos) << e;
  EXPECT_DOUBLE_EQ(c.map3d.min_stair_opening_m2, 0.2);
  e = error_of(shipped_with("min_stair_opening_m2: 0.2", "min_stair_opening_m2: -1"));
  EXPECT_NE(e.find("map3d.min_stair_opening_m2"), std::string::npos) << e;
  e = error_of(shipped_with("occlusion_check: true", "occlusion_check: maybe"));
  EXPECT_NE(e.find("retrieval.occlusion_check"), std::string::npos) << e;
  e = error_of(shipped_with("occlusion_tolerance_m: 0.3", "occlusion_tolerance_m: 5"));
  EXPECT_NE(e.find("retrieval.occlusion_tolerance_m"), std::string::npos) << e;
  e = error_of(shipped_with("target_height_m: 0.5", "target_height_m: -0.5"));
  EXPECT_NE(e.find("retrieval.target_height_m"), std::string::npos) << e;
}

TEST(MemoryConfig, ATypoedKeyIsRefused) {
  const std::string e = error_of(shipped_with("lambda_per_m:", "lamda_per_m:"));
  EXPECT_NE(e.find("unknown key 'retrieval.lamda_per_m'"), std::string::npos) << e;
}

TEST(MemoryConfig, AnInvertedDistanceBandIsRefused) {
  const std::string e = error_of(shipped_with("max_distance_m: 5.0", "max_distance_m: 0.2"));
  EXPECT_NE(e.find("retrieval.max_distance_m"), std::string::npos) << e;
}

TEST(MemoryConfig, BadCategoryNamesAreRefused) {
  EXPECT_NE(error_of(shipped_with("objects: [chair,", "objects: [Chair,")).find("lower_snake_case"), std::string::npos);
  EXPECT_NE(error_of(shipped_with("rooms: [bedroom,", "rooms: [kitchen,")).find("kitchen"), std::string::npos);
}

}  // namespace
