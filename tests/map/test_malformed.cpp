// Malformed or missing episode logs: each kind gives an error naming the file and the field;
// fsnav-map's command line turns them into exit codes and messages.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <fstream>
#include <functional>
#include <sstream>

#include "fsnav/common/image.hpp"
#include "fsnav/common/process.hpp"
#include "fsnav/map/cli.hpp"
#include "sample_log.hpp"

namespace fsnav::map {
namespace {

using nlohmann::json;
using testing::sample_log;
using testing::TempDir;
namespace fs = std::filesystem;

struct LogFixture : ::testing::Test {
  TempDir tmp{::testing::UnitTest::GetInstance()->current_test_info()->name()};
  std::string dir;

  void SetUp() override {
    const auto written = episode_log::write_episode_log(sample_log(), tmp.path().string());
    ASSERT_TRUE(written) << written.error();
    dir = *written;
  }
  std::string file(const std::string& name) const { return (fs::path(dir) / name).string(); }
  void edit_json(const std::function<void(json&)>& change) const {
    std::ifstream in(file("episode.json"));
    json j = json::parse(in);
    change(j);
    std::ofstream(file("episode.json")) << j.dump();
  }
  // The read error, which must name the file and the field.
  std::string error() const {
    const auto log = episode_log::read_episode_log(dir);
    return log ? std::string("no error") : log.error();
  }
};

void expect_has(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: " << text;
}

Image grey(int width, int height, uint8_t value) {
  Image image = make_image(width, height, 1);
  std::fill(image.pixels.begin(), image.pixels.end(), value);
  return image;
}

TEST_F(LogFixture, SampleLogReads) { EXPECT_EQ(error(), "no error"); }

TEST_F(LogFixture, MissingDirectory) {
  const auto log = episode_log::read_episode_log(dir + "-nowhere");
  ASSERT_FALSE(log);
  expect_has(log.error(), dir + "-nowhere");
  expect_has(log.error(), "not an episode log directory");
}

TEST_F(LogFixture, MissingJson) {
  fs::remove(file("episode.json"));
  expect_has(error(), file("episode.json"));
  expect_has(error(), "missing");
}

TEST_F(LogFixture, TruncatedJson) {
  std::ofstream(file("episode.json")) << "{\"format\": \"fsnav-episode-log/1\", \"episode_id\": ";
  expect_has(error(), file("episode.json"));
  expect_has(error(), "not valid JSON");
}

TEST_F(LogFixture, WrongFormat) {
  edit_json([](json& j) { j["format"] = "fsnav-episode-log/0"; });
  expect_has(error(), "field 'format' must be \"fsnav-episode-log/1\", got \"fsnav-episode-log/0\"");
}

TEST_F(LogFixture, MissingTopLevelField) {
  edit_json([](json& j) { j.erase("goal_category"); });
  expect_has(error(), file("episode.json"));
  expect_has(error(), "field 'goal_category' is missing");
}

TEST_F(LogFixture, WrongTypeInTheTrajectory) {
  edit_json([](json& j) { j["trajectory"][3]["x"] = nullptr; });
  expect_has(error(), "field 'trajectory[3].x'");
  expect_has(error(), "must be a number, got null");
}

TEST_F(LogFixture, WrongTypeInAFloorGrid) {
  edit_json([](json& j) { j["floors"][0]["grid"]["rows"] = "80"; });
  expect_has(error(), "field 'floors[0].grid.rows'");
  expect_has(error(), "must be an integer, got \"80\"");
}

TEST_F(LogFixture, NonPositiveResolution) {
  edit_json([](json& j) { j["floors"][0]["grid"]["resolution"] = 0; });
  expect_has(error(), "field 'floors[0].grid.resolution' must be > 0, got 0");
}

TEST_F(LogFixture, MalformedFootprintPoint) {
  edit_json([](json& j) { j["floors"][0]["goal_instances"][0]["footprint"][1] = json::array({1.0}); });
  expect_has(error(), "floors[0].goal_instances[0].footprint[1]");
  expect_has(error(), "[x, y]");
}

TEST_F(LogFixture, PngNameOutsideTheLog) {
  edit_json([](json& j) { j["floors"][0]["occupancy_png"] = "../elsewhere.png"; });
  expect_has(error(), "floors[0].occupancy_png");
}

TEST_F(LogFixture, MissingValuePng) {
  fs::remove(file("value.f0.png"));
  expect_has(error(), file("value.f0.png"));
  expect_has(error(), "floors[0].value_png");
  expect_has(error(), "missing");
}

TEST_F(LogFixture, GarbagePng) {
  std::ofstream(file("occupancy.f0.png")) << "not a png at all";
  expect_has(error(), file("occupancy.f0.png"));
  expect_has(error(), "not a readable PNG");
}

TEST_F(LogFixture, PngOfTheWrongSize) {
  ASSERT_TRUE(write_file(file("occupancy.f0.png"), encode_png(grey(10, 10, 255))));
  expect_has(error(), file("occupancy.f0.png"));
  expect_has(error(), "10×10 pixels, the grid says 100×80");
}

TEST_F(LogFixture, ValuePngThatIsNot16Bit) {
  ASSERT_TRUE(write_file(file("value.f0.png"), encode_png(grey(100, 80, 3))));
  expect_has(error(), file("value.f0.png"));
  expect_has(error(), "16-bit");
}

TEST_F(LogFixture, OccupancyPixelOutsideTheCodes) {
  Image image = grey(100, 80, 255);
  image.pixels[5] = 7;
  ASSERT_TRUE(write_file(file("occupancy.f0.png"), encode_png(image)));
  expect_has(error(), file("occupancy.f0.png"));
  expect_has(error(), "pixel (5, 0) = 7");
}

TEST_F(LogFixture, RoomIndexBeyondTheRoomTypes) {
  edit_json([](json& j) { j["room_types"] = json::array({"kitchen"}); });
  expect_has(error(), file("rooms.f0.png"));
  expect_has(error(), "room index 2");
}

// ---------------------------------------------------------------- the command line
struct Cli {
  int code = 0;
  std::string out;
  std::string err;
};

Cli run(const std::vector<std::string>& args) {
  std::ostringstream out, err;
  Cli c;
  c.code = run_map_cli(args, out, err);
  c.out = out.str();
  c.err = err.str();
  return c;
}

TEST_F(LogFixture, CliUsageErrors) {
  EXPECT_EQ(run({}).code, 2);
  expect_has(run({}).err, "missing EPISODE_LOG");
  expect_has(run({dir}).err, "missing --out");
  EXPECT_EQ(run({dir, "--out", file("m.png"), "--zoom", "2"}).code, 2);
  expect_has(run({dir, "--out", file("m.png"), "--zoom", "2"}).err, "unknown flag '--zoom'; allowed flags: --out PNG");
  expect_has(run({dir, "--out", file("m.png"), "--floor", "top"}).err, "--floor 'top'");
  expect_has(run({dir, "--out"}).err, "--out needs a value");
  expect_has(run({dir, "also", "--out", file("m.png")}).err, "unexpected argument 'also'");
}

TEST_F(LogFixture, CliHelpPrintsTheUsageAndWritesNothing) {
  for (const std::string flag : {"--help", "-h"}) {
    const Cli c = run({flag});
    EXPECT_EQ(c.code, 0) << flag << ": " << c.err;
    EXPECT_EQ(c.out.rfind("usage: fsnav-map EPISODE_LOG [FLAGS]", 0), 0u) << c.out;
    EXPECT_NE(c.out.find("--out PNG"), std::string::npos) << c.out;
  }
}

TEST_F(LogFixture, CliMalformedLogIsExitOneWithTheReason) {
  edit_json([](json& j) { j.erase("trajectory"); });
  const Cli c = run({dir, "--out", file("m.png")});
  EXPECT_EQ(c.code, 1);
  expect_has(c.err, "field 'trajectory' is missing");
  EXPECT_FALSE(fs::exists(file("m.png")));
}

TEST_F(LogFixture, CliUnknownFloorIsExitOne) {
  const Cli c = run({dir, "--out", file("m.png"), "--floor", "3"});
  EXPECT_EQ(c.code, 1);
  expect_has(c.err, "floor 3 is not in the log");
}

TEST_F(LogFixture, CliMalformedBuildingIsExitOne) {
  std::ofstream(file("building.json")) << "{\"format\": \"fsnav-building/1\"}";
  const Cli c = run({dir, "--out", file("m.png"), "--building", file("building.json")});
  EXPECT_EQ(c.code, 1);
  expect_has(c.err, file("building.json"));
}

TEST_F(LogFixture, CliWritesThePictureFindingTheEpisodeById) {
  const std::string png = (tmp.path() / "maps" / "m.png").string();
  const Cli c = run({tmp.path().string(), "--episode", "reactive_only/sample:7", "--out", png});
  ASSERT_EQ(c.code, 0) << c.err;
  expect_has(c.err, "building '' not found");  // the sample log names no building
  const auto bytes = read_file(png);
  ASSERT_TRUE(bytes);
  const auto image = decode_image(*bytes);
  ASSERT_TRUE(image) << image.error();
  EXPECT_GT(image->width, 2 * 100);
}

// The executable itself, as fsnav-eval's report.map_command runs it.
TEST_F(LogFixture, ExecutableExitCodes) {
  const std::string png = file("exe.png");
  ProcessSpec good{std::string(FSNAV_BIN_DIR) + "/fsnav-map", {dir, "--out", png}, {}, file("exe.log"), file("exe.log")};
  Process p(good);
  const auto status = p.wait(std::chrono::seconds(30));
  ASSERT_TRUE(status);
  EXPECT_EQ(*status, 0);
  EXPECT_TRUE(fs::exists(png));
  ProcessSpec bad{std::string(FSNAV_BIN_DIR) + "/fsnav-map", {dir + "-nowhere", "--out", png}, {}, file("bad.log"),
                  file("bad.log")};
  Process q(bad);
  const auto bad_status = q.wait(std::chrono::seconds(30));
  ASSERT_TRUE(bad_status);
  EXPECT_EQ(*bad_status, 1);
}

}  // namespace
}  // namespace fsnav::map
