// The building loader accepts the contract and rejects each kind of malformed file with a
// message naming the file, the field and the problem.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "fsnav/building/building.hpp"
#include "sim_fixtures.hpp"

using namespace fsnav::sim_bridge;
namespace building = fsnav::building;
using namespace fsnav::sim_bridge::testing;
using nlohmann::json;

namespace {

class BuildingFile : public ::testing::Test {
 protected:
  BuildingFile() : dir_("building") {
    write_grey_png(dir_.file("b.f0.nav.png"), 40, 20, 255);
    write_grey_png(dir_.file("b.f1.nav.png"), 40, 20, 255);
    write_grey_png(dir_.file("b.f0.solid.png"), 40, 20, 0);
    write_grey_png(dir_.file("small.png"), 30, 20, 0);
    doc_ = json::parse(R"({"format": "fsnav-building/1", "name": "b", "resolution_m": 0.05, "wall_height_m": 2.5,
      "floors": [{"index": 0, "elevation_m": 0.0, "origin_m": [0.0, 0.0], "navigable": "b.f0.nav.png", "solid": "b.f0.solid.png"},
                 {"index": 1, "elevation_m": 3.0, "origin_m": [0.0, 0.0], "navigable": "b.f1.nav.png"}],
      "objects": [{"id": 1, "category": "bed", "floor": 0, "box_m": [0.5, 0.2, 1.5, 0.8], "z_m": [0.0, 0.6]}],
      "stairs": [{"id": 1, "lower_floor": 0, "upper_floor": 1, "bottom_m": [0.2, 0.5], "top_m": [1.8, 0.5], "width_m": 0.5}]})");
  }

  // Loads doc_ and returns the error (empty when it loaded).
  std::string load_error() {
    const std::string path = dir_.file("b.json");
    write_text(path, doc_.dump());
    auto b = building::load_building(path);
    return b ? std::string() : b.error();
  }

  TempDir dir_;
  json doc_;
};

TEST_F(BuildingFile, ValidFileLoads) {
  write_text(dir_.file("b.json"), doc_.dump());
  auto b = building::load_building(dir_.file("b.json"));
  ASSERT_TRUE(b) << b.error();
  EXPECT_EQ(b->floors.size(), 2u);
  EXPECT_EQ(b->objects.size(), 1u);
  EXPECT_EQ(b->stairs.size(), 1u);
  EXPECT_TRUE(b->floors[0].navigable_at(1.9, 0.9));
  // Floor 1 has no solid file: everything that is neither navigable nor in a box is solid.
  EXPECT_EQ(b->floors[1].solid.at(0, 0), 0);
}

TEST_F(BuildingFile, MissingFieldIsNamed) {
  doc_["objects"][0].erase("z_m");
  const std::string e = load_error();
  EXPECT_NE(e.find("b.json"), std::string::npos) << e;
  EXPECT_NE(e.find("field 'objects[0].z_m' is missing"), std::string::npos) << e;
}

TEST_F(BuildingFile, WrongFormatTagIsRejected) {
  doc_["format"] = "fsnav-building/2";
  EXPECT_NE(load_error().find("field 'format' must be \"fsnav-building/1\", got \"fsnav-building/2\""), std::string::npos);
}

TEST_F(BuildingFile, PngSizeMismatchIsRejected) {
  doc_["floors"][0]["solid"] = "small.png";
  const std::string e = load_error();
  EXPECT_NE(e.find("field 'floors[0].solid' names PNG 'small.png', which is 30x20 but the navigable PNG is 40x20"), std::string::npos) << e;
}

TEST_F(BuildingFile, ObjectOffTheMapIsRejected) {
  doc_["objects"][0]["box_m"] = {1.5, 0.2, 2.5, 0.8};
  const std::string e = load_error();
  EXPECT_NE(e.find("field 'objects[0].box_m' holds box [1.5, 0.2, 2.5, 0.8], which lies off the map of floor 0"), std::string::npos) << e;
}

TEST_F(BuildingFile, StairToMissingFloorIsRejected) {
  doc_["stairs"][0]["upper_floor"] = 4;
  EXPECT_NE(load_error().find("field 'stairs[0].upper_floor' names floor 4, which does not exist"), std::string::npos);
}

TEST_F(BuildingFile, UnknownCategoryIsRejected) {
  doc_["objects"][0]["category"] = "spaceship";
  EXPECT_NE(load_error().find("field 'objects[0].category' names an unknown category 'spaceship'"), std::string::npos);
}

TEST_F(BuildingFile, MissingPngAndBadJsonAreReported) {
  doc_["floors"][1]["navigable"] = "nope.png";
  EXPECT_NE(load_error().find("field 'floors[1].navigable' names PNG '" + dir_.file("nope.png") + "', which cannot be read"), std::string::npos);
  write_text(dir_.file("bad.json"), "{\"format\": ");
  auto b = building::load_building(dir_.file("bad.json"));
  ASSERT_FALSE(b);
  EXPECT_NE(b.error().find("not valid JSON"), std::string::npos);
}

TEST_F(BuildingFile, WrittenBuildingLoadsBackTheSame) {
  building::Building room = box_room(3.0, 2.0, 2);
  room.objects.push_back({1, "chair", 0, 1.0, 0.5, 1.5, 1.0, 0.0, 0.9});
  building::derive_masks(room);
  auto path = building::write_building(room, dir_.str());
  ASSERT_TRUE(path) << path.error();
  auto back = building::load_building(*path);
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(back->floors[0].navigable.cells, room.floors[0].navigable.cells);
  EXPECT_EQ(back->floors[0].solid.cells, room.floors[0].solid.cells);
  EXPECT_EQ(back->objects[0].category, "chair");
}

}  // namespace
