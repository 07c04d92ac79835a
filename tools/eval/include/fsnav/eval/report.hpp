#pragma once
// The paper's tables and figures from a results file: Table 1 (SR/SPL per benchmark),
// Table 2 (ablations: SR, SPL, Calls, Img, Think, with the paired statistics against
// full), the SR-against-calls plot, the failure-decomposition bar chart (PNG through
// gnuplot) and links to per-episode top-down maps and 3-D views (with their .bt), as
// report.md and report.html.
#include <string>
#include <vector>

#include "fsnav/eval/arms.hpp"
#include "fsnav/eval/record.hpp"
#include "fsnav/eval/stats.hpp"

namespace fsnav::eval {

struct ReportOptions {
  std::string gnuplot = "gnuplot";  // empty: no charts
  BootstrapOptions bootstrap;
  int maps_per_class = 2;  // failed episodes of full shown per failure class
  // Optional map renderer, run for a chosen episode whose map is not there yet. Each
  // argument may hold {episode} {arm} {log_dir} {png} {bin_dir}; empty: only existing maps are linked.
  std::vector<std::string> map_command;
  // The same for the episode's 3-D view: {png} the perspective picture, {bt} where the renderer
  // copies the episode's map3d.bt (fsnav-map --3d --bt-out); the report links both.
  std::vector<std::string> map3d_command;
  std::string log_dir;  // where the stack's episode logs are, for {log_dir}
  std::string bin_dir;  // the stack's binaries (fsnav-eval's --stack-bin-dir, stack.bin_dir), for {bin_dir}
};

struct BenchmarkStatistics {
  std::string benchmark;
  Statistics statistics;
  // The cross-floor split of the benchmark (of_cross_floor) and how many of its episodes
  // are in it; its rows appear in Table 1 when some record of the benchmark says.
  Statistics cross_floor;
  EpisodeCounts counts;
  bool has_cross_floor_split() const { return counts.unrecorded < counts.episodes; }
};
// Statistics of the benchmark's cross-floor split, as JSON (stats --json): the Statistics
// fields plus "episodes" (in the split) and "of_episodes" (of the benchmark's).
nlohmann::json cross_floor_json(const BenchmarkStatistics& b);

std::vector<BenchmarkStatistics> statistics_per_benchmark(const std::vector<EpisodeRecord>& records,
                                                          const ArmCatalog& catalog, const BootstrapOptions& options);

// Plain-text tables for the terminal.
std::string format_tables(const std::vector<BenchmarkStatistics>& statistics, const ArmCatalog& catalog);

struct ReportFiles {
  std::string markdown;
  std::string html;
  std::vector<std::string> figures;
  std::vector<std::string> warnings;  // e.g. gnuplot missing: the report is still written
};

// Where the report looks for an episode's top-down map: <out_dir>/maps/<arm>/<episode>.png
// (characters outside [A-Za-z0-9._-] in the episode id become '_').
std::string map_path(const std::string& out_dir, const std::string& arm, const std::string& episode_id);

ReportFiles write_report(const std::vector<EpisodeRecord>& records, const ArmCatalog& catalog,
                         const std::string& out_dir, const ReportOptions& options);

}  // namespace fsnav::eval
