// The report: tables, charts through gnuplot, map links; a missing gnuplot degrades to a
// report without charts.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "eval_fixtures.hpp"
#include <nlohmann/json.hpp>

#include "fsnav/eval/report.hpp"
#include "fsnav/eval/results_file.hpp"
#include "temp_dir.hpp"

namespace fsnav::eval {
namespace {

using testing::finished;
using testing::read_text;
using testing::TempDir;

ArmCatalog catalog() { return load_arms(Config::load(std::string(FSNAV_SOURCE_DIR) + "/config/arms.yaml")); }

std::vector<EpisodeRecord> records() {
  std::vector<EpisodeRecord> out;
  for (int i = 0; i < 20; ++i) {
    const std::string id = "E" + std::to_string(i);
    auto full = finished(id, "full", i < 14 ? FailureClass::None : FailureClass::FalsePositive, 0.5);
    full.counters.calls = 5;
    full.counters.image_calls = 3;
    auto greedy = finished(id, "greedy_frontier", i < 11 ? FailureClass::None : FailureClass::NoFrontier, 0.4);
    greedy.counters.calls = 1;
    out.push_back(full);
    out.push_back(greedy);
    auto other = finished(id, "full", i < 5 ? FailureClass::None : FailureClass::StepOut, 0.2);
    other.benchmark = "mp3d-like";
    out.push_back(other);
  }
  return out;
}

TEST(EvalReport, TablesChartsAndMapLinks) {
  TempDir dir;
  const std::string out = dir.path().string();
  testing::write_text(map_path(out, "full", "E14"), "png");
  ReportOptions options;
  options.bootstrap = {1000, 1};
  const ReportFiles files = write_report(records(), catalog(), out, options);
  const std::string md = read_text(files.markdown);
  EXPECT_NE(md.find("Table 1"), std::string::npos);
  EXPECT_NE(md.find("bench SR"), std::string::npos);
  EXPECT_NE(md.find("mp3d-like SPL"), std::string::npos);
  // No record here carries the end state (an older file): DTS "-".
  EXPECT_NE(md.find("| Ours (Full) | 70.00 | 35.00 | - | 25.00 | 5.00 | - |"), std::string::npos) << md;
  EXPECT_NE(md.find("Success rule: unrecorded."), std::string::npos) << md;
  EXPECT_NE(md.find("Table 2: ablations on bench"), std::string::npos);
  EXPECT_NE(md.find("| Greedy Frontier | 55.00 | 22.00 | 1.00 | 0.00 | 0.0 | 15.00 |"), std::string::npos) << md;
  EXPECT_NE(md.find("[map](maps/full/E14.png)"), std::string::npos) << md;
  EXPECT_NE(md.find("| not logged | not logged | not logged |"), std::string::npos) << md;  // E15 has none
  EXPECT_NE(read_text(files.html).find("<table>"), std::string::npos);
  EXPECT_TRUE(files.warnings.empty()) << files.warnings.front();
  // Two charts for bench; mp3d-like has no arm to compare, so only its SR-calls plot.
  ASSERT_EQ(files.figures.size(), 3u);
  for (const auto& png : files.figures) {
    const std::string bytes = read_text(png);
    ASSERT_GT(bytes.size(), 8u) << png;
    EXPECT_EQ(bytes.substr(1, 3), "PNG") << png;
  }
}

// Ten episodes of gibson-train under SemExp's rule: full succeeds on 0-6 and misses 7-8
// near the goal; the base succeeds on 0-4, misses 5-7 near the goal, stops far on 8.
std::vector<EpisodeRecord> scored_records() {
  std::vector<EpisodeRecord> out;
  for (int i = 0; i < 10; ++i) {
    for (const std::string arm : {"full", "reactive_only"}) {
      const int successes = arm == "full" ? 7 : 5;
      FailureClass failure = i < successes ? FailureClass::None : FailureClass::NearMiss;
      if (i == 9 || (arm == "reactive_only" && i == 8)) failure = FailureClass::FalsePositive;
      EpisodeRecord r = finished("G" + std::to_string(i), arm, failure, 0.5);
      r.benchmark = "gibson-train";
      r.success_rule = "semexp_footprint";
      const bool success = failure == FailureClass::None;
      // DTS: 0 on success, 0.5 m for a near miss, 4 m for a false positive.
      r.end = EndState{success ? 0.0 : failure == FailureClass::NearMiss ? 0.5 : 4.0, {1, 1, 0}, 0,
                       success ? 0.8 : failure == FailureClass::NearMiss ? 1.2 : 6.0};
      out.push_back(r);
    }
  }
  return out;
}

TEST(EvalReport, DtsNearMissStopDistanceAndRuleAreShown) {
  TempDir dir;
  ReportOptions options;
  options.bootstrap = {500, 1};
  const ReportFiles files = write_report(scored_records(), catalog(), dir.path().string(), options);
  const std::string md = read_text(files.markdown);
  EXPECT_NE(md.find("gibson-train DTS"), std::string::npos) << md;
  // full: (2 × 0.5 + 4) / 10 = 0.50 m; the base: (3 × 0.5 + 2 × 4) / 10 = 0.95 m.
  EXPECT_NE(md.find("| Ours (Full) | 70.00 | 35.00 | 0.50 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 50.00 | 25.00 | 0.95 |"), std::string::npos) << md;
  EXPECT_NE(md.find("Success rule: semexp_footprint."), std::string::npos) << md;
  EXPECT_NE(md.find("| false_positive | near_miss | false_negative |"), std::string::npos) << md;
  // The base: false positives 20 % (+10 points on full), near misses 30 % (+10).
  EXPECT_NE(md.find("| 20.00 (10.00) | 30.00 (10.00) |"), std::string::npos) << md;
  EXPECT_NE(md.find("Goal STOPs on gibson-train"), std::string::npos) << md;
  // full's goal STOPs: 7 at 0.8 m, 2 at 1.2 m, 1 at 6 m.
  EXPECT_NE(md.find("| 0 | 7 | 2 | 0 | 0 | 0 | 1 | 0 | 10/10 |"), std::string::npos) << md;
  EXPECT_TRUE(files.warnings.empty()) << files.warnings.front();
  const bool drawn = std::any_of(files.figures.begin(), files.figures.end(), [](const std::string& png) {
    return png.find("gibson-train_stop_distance.png") != std::string::npos;
  });
  EXPECT_TRUE(drawn);
  EXPECT_NE(read_text(dir.file("figures/gibson-train_failure_decomposition.dat")).find("near_miss"), std::string::npos);
  const std::string text = format_tables(statistics_per_benchmark(scored_records(), catalog(), {200, 1}), catalog());
  EXPECT_NE(text.find("Success rule on gibson-train: semexp_footprint"), std::string::npos) << text;
}

// Ten hm3d-like episodes, H0-H3 cross-floor: full succeeds on H0 and H4-H9, the base on
// H4-H9 only; one record of H3 under the base is an error line.
std::vector<EpisodeRecord> cross_floor_records() {
  std::vector<EpisodeRecord> out;
  for (int i = 0; i < 10; ++i)
    for (const std::string arm : {"full", "reactive_only"}) {
      const bool success = i >= 4 || (arm == "full" && i == 0);
      EpisodeRecord r = finished("H" + std::to_string(i), arm, success ? FailureClass::None : FailureClass::StepOut, 0.5);
      if (arm == "reactive_only" && i == 3) r = testing::errored("H3", arm);
      r.benchmark = "hm3d-like";
      r.cross_floor = i < 4;
      out.push_back(r);
    }
  return out;
}

TEST(EvalReport, CrossFloorSplitHasItsOwnTable1RowsWithItsCounts) {
  TempDir dir;
  // Through a results file, as fsnav-eval report reads it.
  const std::string results = dir.file("episodes.jsonl");
  std::string text;
  for (const auto& r : cross_floor_records()) text += to_json_line(r) + "\n";
  testing::write_text(results, text);
  const auto records = load_results(results).records;
  ReportOptions options;
  options.gnuplot = "";
  options.bootstrap = {200, 1};
  const std::string md = read_text(write_report(records, catalog(), dir.path().string(), options).markdown);
  EXPECT_NE(md.find("| Ours (Full) | 70.00 | 35.00 | - |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Reactive base only | 66.67 | 33.33 | - |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Ours (Full), cross-floor | 25.00 | 12.50 | - |"), std::string::npos) << md;
  EXPECT_NE(md.find("| Reactive base only, cross-floor | 0.00 | 0.00 | - |"), std::string::npos) << md;
  EXPECT_NE(md.find("exists only on other floors than the start. Episodes: hm3d-like 4 of 10."), std::string::npos) << md;
  // The same rows and counts in the terminal tables and stats --json.
  const auto statistics = statistics_per_benchmark(records, catalog(), options.bootstrap);
  const std::string terminal = format_tables(statistics, catalog());
  EXPECT_NE(terminal.find("Ours (Full), cross-floor"), std::string::npos) << terminal;
  EXPECT_NE(terminal.find("hm3d-like 4 of 10."), std::string::npos) << terminal;
  const auto json = cross_floor_json(statistics.at(0));
  EXPECT_EQ(json["episodes"], 4);
  EXPECT_EQ(json["of_episodes"], 10);
  EXPECT_EQ(json["arms"]["full"]["episodes"], 4);
  EXPECT_EQ(json["arms"]["reactive_only"]["episodes"], 3);
  EXPECT_EQ(json["arms"]["reactive_only"]["errors"], 1);
  EXPECT_DOUBLE_EQ(json["arms"]["full"]["sr"].get<double>(), 25.0);
}

TEST(EvalReport, RecordsThatDoNotSayGiveNoCrossFloorRows) {
  TempDir dir;
  ReportOptions options;
  options.gnuplot = "";
  options.bootstrap = {200, 1};
  const std::string md = read_text(write_report(records(), catalog(), dir.path().string(), options).markdown);
  EXPECT_EQ(md.find("cross-floor"), std::string::npos) << md;
}

TEST(EvalReport, WithoutGnuplotTheReportIsStillWritten) {
  TempDir dir;
  ReportOptions options;
  options.gnuplot = dir.file("no-such-gnuplot");
  options.bootstrap = {200, 1};
  const ReportFiles files = write_report(records(), catalog(), dir.path().string(), options);
  EXPECT_TRUE(files.figures.empty());
  EXPECT_FALSE(files.warnings.empty());
  EXPECT_NE(read_text(files.markdown).find("Table 2"), std::string::npos);
}

// No charts, a quick bootstrap, one map per failure class: what the map-hook tests need.
ReportOptions one_map_per_class() {
  ReportOptions options;
  options.gnuplot.clear();
  options.bootstrap = {200, 1};
  options.maps_per_class = 1;
  return options;
}

TEST(EvalReport, MapRendererHookIsCalledForMissingMaps) {
  TempDir dir;
  ReportOptions options = one_map_per_class();
  // A stand-in renderer: copies a file to {png}.
  const std::string source = dir.file("source.png");
  testing::write_text(source, "fake png");
  options.map_command = {"/bin/cp", source, "{png}"};
  const ReportFiles files = write_report(records(), catalog(), dir.path().string(), options);
  EXPECT_TRUE(std::filesystem::exists(map_path(dir.path().string(), "full", "E14")));
  EXPECT_FALSE(std::filesystem::exists(map_path(dir.path().string(), "full", "E15")));  // one per class
  EXPECT_NE(read_text(files.markdown).find("[map](maps/full/E14.png)"), std::string::npos);
}

// {bin_dir} is the stack's binaries, so a run of other binaries (--stack-bin-dir) draws its
// maps with its own renderer rather than one relative to the working directory.
TEST(EvalReport, MapRendererIsFoundInTheStacksBinDir) {
  TempDir dir;
  ReportOptions options = one_map_per_class();
  const std::string bin = dir.file("stack-bin");
  std::filesystem::create_directories(bin);
  const std::string renderer = bin + "/fake-map";
  testing::write_text(renderer, "#!/bin/sh\necho drawn > \"$1\"\n");
  std::filesystem::permissions(renderer, std::filesystem::perms::owner_all);
  options.bin_dir = bin;
  options.map_command = {"{bin_dir}/fake-map", "{png}"};
  const ReportFiles files = write_report(records(), catalog(), dir.path().string(), options);
  EXPECT_TRUE(files.warnings.empty()) << files.warnings.front();
  EXPECT_EQ(read_text(map_path(dir.path().string(), "full", "E14")), "drawn\n");
}

// A renderer that fails says how: its exit status and the program, in the report's warnings.
TEST(EvalReport, AFailingMapRendererIsNamedWithItsExitStatus) {
  TempDir dir;
  ReportOptions options = one_map_per_class();
  options.map_command = {"/bin/sh", "-c", "exit 3"};
  const ReportFiles files = write_report(records(), catalog(), dir.path().string(), options);
  ASSERT_FALSE(files.warnings.empty());
  EXPECT_NE(files.warnings.front().find("map renderer failed for "), std::string::npos) << files.warnings.front();
  EXPECT_NE(files.warnings.front().find("exit status 3 (/bin/sh)"), std::string::npos) << files.warnings.front();
}

TEST(EvalReport, The3dViewAndItsBtAreRenderedAndLinkedBesideTheMap) {
  TempDir dir;
  ReportOptions options = one_map_per_class();
  // A stand-in for fsnav-map --3d: writes {png} and copies the .bt to {bt}.
  const std::string source = dir.file("source.bin");
  testing::write_text(source, "fake");
  options.map3d_command = {"/bin/sh", "-c", "cp \"$0\" \"$1\" && cp \"$0\" \"$2\"", source, "{png}", "{bt}"};
  const ReportFiles files = write_report(records(), catalog(), dir.path().string(), options);
  const std::string md = read_text(files.markdown);
  EXPECT_NE(md.find("| not logged | [3-D](maps/full/E14.3d.png) | [.bt](maps/full/E14.bt) |"), std::string::npos)
      << md;
  EXPECT_NE(read_text(files.html).find("<a href=\"maps/full/E14.bt\">.bt</a>"), std::string::npos);
}

TEST(EvalReport, TerminalTablesListEveryArm) {
  const auto text = format_tables(statistics_per_benchmark(records(), catalog(), {200, 1}), catalog());
  EXPECT_NE(text.find("Greedy Frontier"), std::string::npos);
  EXPECT_NE(text.find("rescan fired"), std::string::npos);
}

}  // namespace
}  // namespace fsnav::eval
