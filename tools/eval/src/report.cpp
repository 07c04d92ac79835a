#include "fsnav/eval/report.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

#include "charts.hpp"
#include "fsnav/common/process.hpp"

namespace fsnav::eval {

namespace fs = std::filesystem;

namespace {

struct Table {
  std::string title;
  std::vector<std::string> headers;
  std::vector<std::vector<std::string>> rows;
};

std::string fixed(double value, int decimals) {
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string p_value(double p) { return p < 0.001 ? "<0.001" : fixed(p, 3); }

std::string html_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string to_markdown(const Table& t) {
  std::string out = "**" + t.title + "**\n\n|";
  for (const auto& h : t.headers) out += " " + h + " |";
  out += "\n|";
  for (size_t i = 0; i < t.headers.size(); ++i) out += i == 0 ? "---|" : "---:|";
  out += "\n";
  for (const auto& row : t.rows) {
    out += "|";
    for (const auto& cell : row) out += " " + cell + " |";
    out += "\n";
  }
  return out + "\n";
}

std::string to_html(const Table& t) {
  std::string out = "<h3>" + html_escape(t.title) + "</h3>\n<table>\n<tr>";
  for (const auto& h : t.headers) out += "<th>" + html_escape(h) + "</th>";
  out += "</tr>\n";
  for (const auto& row : t.rows) {
    out += "<tr>";
    for (size_t i = 0; i < row.size(); ++i) out += (i == 0 ? "<td>" : "<td class=\"n\">") + html_escape(row[i]) + "</td>";
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

std::string to_text(const Table& t) {
  std::vector<size_t> width(t.headers.size());
  for (size_t i = 0; i < t.headers.size(); ++i) width[i] = t.headers[i].size();
  for (const auto& row : t.rows)
    for (size_t i = 0; i < row.size() && i < width.size(); ++i) width[i] = std::max(width[i], row[i].size());
  auto line = [&](const std::vector<std::string>& cells) {
    std::string out;
    for (size_t i = 0; i < cells.size(); ++i) {
      const std::string pad(width[i] - cells[i].size(), ' ');
      out += i == 0 ? cells[i] + pad : "  " + pad + cells[i];
    }
    return out + "\n";
  };
  std::string out = t.title + "\n" + line(t.headers);
  for (const auto& row : t.rows) out += line(row);
  return out + "\n";
}

const Comparison* comparison_of(const Statistics& s, const std::string& arm) {
  for (const auto& c : s.comparisons)
    if (c.arm == arm) return &c;
  return nullptr;
}

// "-" for an arm whose records carry no distance to success (files older than the field).
std::string dts_cell(const ArmSummary& s) { return s.dts_episodes > 0 ? fixed(s.dts_m, 2) : "-"; }

std::string rules_of(const BenchmarkStatistics& b) {
  std::string out;
  for (const auto& rule : b.statistics.success_rules) out += (out.empty() ? "" : ", ") + rule;
  return out;
}

// One Table 1 row: the arm's SR, SPL and DTS per benchmark, from the whole benchmark or
// from its cross-floor split; "-" where the arm has no finished episode there.
std::vector<std::string> main_row(const std::vector<BenchmarkStatistics>& all, const std::string& arm,
                                  const std::string& label, bool cross_floor) {
  std::vector<std::string> row{label};
  for (const auto& b : all) {
    const auto& arms = (cross_floor ? b.cross_floor : b.statistics).arms;
    const auto it = std::find_if(arms.begin(), arms.end(), [&](const ArmSummary& s) { return s.arm == arm; });
    const bool none = it == arms.end() || it->episodes == 0;
    row.push_back(none ? "-" : fixed(it->sr, 2));
    row.push_back(none ? "-" : fixed(it->spl, 2));
    row.push_back(none ? "-" : dts_cell(*it));
  }
  return row;
}

bool any_cross_floor_split(const std::vector<BenchmarkStatistics>& all) {
  return std::any_of(all.begin(), all.end(), [](const BenchmarkStatistics& b) { return b.has_cross_floor_split(); });
}

Table table_main(const std::vector<BenchmarkStatistics>& all, const ArmCatalog& catalog) {
  Table t{"Table 1: SR and SPL (%), DTS (m) per benchmark", {"Method"}, {}};
  std::vector<std::string> arms;
  for (const auto& b : all) {
    t.headers.push_back(b.benchmark + " SR");
    t.headers.push_back(b.benchmark + " SPL");
    t.headers.push_back(b.benchmark + " DTS");
    for (const auto& s : b.statistics.arms)
      if (std::find(arms.begin(), arms.end(), s.arm) == arms.end()) arms.push_back(s.arm);
  }
  for (const auto& arm : arms) t.rows.push_back(main_row(all, arm, charts::label_of(catalog, arm), false));
  if (!any_cross_floor_split(all)) return t;
  for (const auto& arm : arms)
    t.rows.push_back(main_row(all, arm, charts::label_of(catalog, arm) + ", " + kCrossFloorSplit, true));
  return t;
}

// Under Table 1: what the cross-floor rows hold, with the episode counts per benchmark.
std::string cross_floor_note(const std::vector<BenchmarkStatistics>& all) {
  if (!any_cross_floor_split(all)) return "";
  std::string out = std::string("Rows marked ") + kCrossFloorSplit +
                    ": the episodes whose goal category exists only on other floors than the start. Episodes:";
  for (const auto& b : all) {
    out += " " + b.benchmark + " " + std::to_string(b.counts.cross_floor) + " of " + std::to_string(b.counts.episodes);
    if (b.counts.unrecorded > 0) out += " (" + std::to_string(b.counts.unrecorded) + " unrecorded)";
    out += ";";
  }
  out.back() = '.';
  return out;
}

Table table_ablation(const BenchmarkStatistics& b, const ArmCatalog& catalog) {
  Table t{"Table 2: ablations on " + b.benchmark,
          {"Configuration", "SR", "SPL", "Calls", "Img", "Think (s)", "dSR vs full", "95% CI", "McNemar chi2", "p",
           "episodes", "errors"},
          {}};
  for (const auto& s : b.statistics.arms) {
    std::vector<std::string> row{charts::label_of(catalog, s.arm), fixed(s.sr, 2),       fixed(s.spl, 2),
                                 fixed(s.calls, 2),                fixed(s.img, 2),      fixed(s.think_s, 1)};
    if (const Comparison* c = comparison_of(b.statistics, s.arm)) {
      row.insert(row.end(), {fixed(c->delta_sr, 2), "[" + fixed(c->ci95.lo, 2) + ", " + fixed(c->ci95.hi, 2) + "]",
                             fixed(c->mcnemar.chi2, 2), p_value(c->mcnemar.p)});
    } else {
      row.insert(row.end(), {"-", "-", "-", "-"});
    }
    row.push_back(std::to_string(s.episodes));
    row.push_back(std::to_string(s.errors));
    t.rows.push_back(row);
  }
  return t;
}

Table table_failures(const BenchmarkStatistics& b, const ArmCatalog& catalog) {
  Table t{"Failure classes on " + b.benchmark + " (% of episodes; in brackets, arm minus full in SR points)",
          {"Configuration"},
          {}};
  for (FailureClass failure : kFailureClasses) t.headers.push_back(to_string(failure));
  t.headers.push_back("gap total");
  for (const auto& s : b.statistics.arms) {
    const Comparison* c = comparison_of(b.statistics, s.arm);
    std::vector<std::string> row{charts::label_of(catalog, s.arm)};
    for (size_t k = 0; k < kFailureClasses.size(); ++k)
      row.push_back(fixed(s.failure_rate[k], 2) + (c ? " (" + fixed(c->failure_delta[k], 2) + ")" : ""));
    row.push_back(c ? fixed(c->delta_sr, 2) : "-");
    t.rows.push_back(row);
  }
  return t;
}

Table table_rates(const BenchmarkStatistics& b, const ArmCatalog& catalog) {
  Table t{"Rescan and gate on " + b.benchmark + " (%)",
          {"Configuration", "rescan fired (of episodes)", "rescan yield (of fired)", "gate veto", "gate fail-open"},
          {}};
  for (const auto& s : b.statistics.arms)
    t.rows.push_back({charts::label_of(catalog, s.arm), fixed(s.rescan_trigger_rate, 1), fixed(s.rescan_yield_rate, 1),
                      fixed(s.gate_veto_rate, 1), fixed(s.gate_fail_open_rate, 1)});
  return t;
}

// What the memory recalled, judged by the sim (its recall audit); empty when no arm recalled.
Table table_recalls(const BenchmarkStatistics& b, const ArmCatalog& catalog) {
  Table t{"Recalled views on " + b.benchmark + " (the sim's line of sight from each recalled keyframe to its query point)",
          {"Configuration", "recalled views / episode", "of which show their point (%)", "Img"},
          {}};
  for (const auto& s : b.statistics.arms)
    if (s.recalled_views > 0)
      t.rows.push_back({charts::label_of(catalog, s.arm), fixed(s.recalled_views, 2), fixed(s.recall_in_sight, 1),
                        fixed(s.img, 2)});
  return t;
}

// Where goal STOPs ended, against the nearest goal box on the robot's floor.
Table table_stop_distance(const BenchmarkStatistics& b, const ArmCatalog& catalog) {
  Table t{"Goal STOPs on " + b.benchmark +
              " by distance to the nearest goal box on the robot's floor (m; success, near miss, false positive)",
          {"Configuration"},
          {}};
  for (size_t bin = 0; bin < kStopDistanceBins; ++bin) t.headers.push_back(stop_distance_bin_label(bin));
  t.headers.push_back("recorded of episodes");
  for (const auto& s : b.statistics.arms) {
    std::vector<std::string> row{charts::label_of(catalog, s.arm)};
    for (long count : s.stop_distance) row.push_back(std::to_string(count));
    row.push_back(std::to_string(s.dts_episodes) + "/" + std::to_string(s.episodes));
    t.rows.push_back(row);
  }
  return t;
}

// Columns: every cause some arm fell back for (none in files older than the causes).
Table table_fallbacks(const BenchmarkStatistics& b, const ArmCatalog& catalog) {
  std::set<std::string> causes;
  for (const auto& s : b.statistics.arms)
    for (const auto& entry : s.fallback_causes) causes.insert(entry.first);
  Table t{"Slow-layer decisions that ended in the reactive base on " + b.benchmark + " (per episode; totals by cause)",
          {"Configuration", "fallbacks"},
          {}};
  t.headers.insert(t.headers.end(), causes.begin(), causes.end());
  for (const auto& s : b.statistics.arms) {
    std::vector<std::string> row{charts::label_of(catalog, s.arm), fixed(s.fallbacks, 2)};
    for (const std::string& cause : causes) {
      const auto it = s.fallback_causes.find(cause);
      row.push_back(std::to_string(it == s.fallback_causes.end() ? 0 : it->second));
    }
    t.rows.push_back(row);
  }
  return t;
}

std::string sanitize(const std::string& id) {
  std::string out = id;
  for (char& c : out)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
  return out;
}

std::string substitute(std::string text, const std::map<std::string, std::string>& values) {
  for (const auto& [key, value] : values)
    for (size_t at = text.find(key); at != std::string::npos; at = text.find(key, at + value.size()))
      text.replace(at, key.size(), value);
  return text;
}

void render_map(const ReportOptions& options, const std::vector<std::string>& command, const EpisodeRecord& r,
                const std::string& png, std::vector<std::string>& warnings) {
  fs::create_directories(fs::path(png).parent_path());
  const std::map<std::string, std::string> values{{"{episode}", r.episode_id},
                                                  {"{arm}", r.arm},
                                                  {"{log_dir}", options.log_dir},
                                                  {"{bin_dir}", options.bin_dir},
                                                  {"{png}", png},
                                                  {"{bt}", fs::path(png).replace_extension("").replace_extension(".bt").string()}};
  ProcessSpec spec;
  spec.program = substitute(command.front(), values);
  for (size_t i = 1; i < command.size(); ++i) spec.args.push_back(substitute(command[i], values));
  try {
    Process process(spec);
    const auto status = process.wait(std::chrono::seconds(60));
    if (!status || *status != 0) {
      const std::string why = status ? "exit status " + std::to_string(*status) : "still running after 60 s";
      warnings.push_back("map renderer failed for " + r.key() + ": " + why + " (" + spec.program + ")");
    }
  } catch (const std::exception& e) {
    warnings.push_back("map renderer cannot run: " + std::string(e.what()));
  }
}

// Failed episodes of full (or of the first arm), a few per class, with their maps.
Table table_maps(const BenchmarkStatistics& b, const std::vector<EpisodeRecord>& records, const std::string& out_dir,
                 const ReportOptions& options, std::vector<std::string>& warnings) {
  Table t{"Top-down maps and 3-D views of chosen failures on " + b.benchmark,
          {"episode", "arm", "failure", "steps", "map", "3-D view", "3-D map (.bt)"}, {}};
  if (b.statistics.arms.empty()) return t;
  const bool has_reference = std::any_of(b.statistics.arms.begin(), b.statistics.arms.end(),
                                         [](const ArmSummary& s) { return s.arm == kReferenceArm; });
  const std::string arm = has_reference ? std::string(kReferenceArm) : b.statistics.arms.front().arm;
  std::map<FailureClass, int> shown;
  for (const auto& r : records) {
    if (r.benchmark != b.benchmark || r.arm != arm || !r.ok() || r.success) continue;
    if (shown[r.failure]++ >= options.maps_per_class) continue;
    const std::string png = map_path(out_dir, r.arm, r.episode_id);
    if (!fs::exists(png) && !options.map_command.empty()) render_map(options, options.map_command, r, png, warnings);
    const std::string png3d = fs::path(png).replace_extension(".3d.png").string();
    const std::string bt = fs::path(png).replace_extension(".bt").string();
    if (!fs::exists(png3d) && !options.map3d_command.empty())
      render_map(options, options.map3d_command, r, png3d, warnings);
    auto link = [&](const std::string& path) { return fs::exists(path) ? fs::relative(path, out_dir).string() : ""; };
    t.rows.push_back({r.episode_id, r.arm, to_string(r.failure), std::to_string(r.steps), link(png), link(png3d),
                      link(bt)});
  }
  return t;
}

// The three map columns of a table_maps row: (label, path) of the top-down map, the 3-D view and its .bt.
std::vector<std::pair<std::string, std::string>> map_links(const std::vector<std::string>& row) {
  return {{"map", row[4]}, {"3-D", row[5]}, {".bt", row[6]}};
}

std::string markdown_link(const std::string& label, const std::string& path) {
  return path.empty() ? "not logged" : "[" + label + "](" + path + ")";
}

const char* kStyle =
    "<style>body{font-family:sans-serif;max-width:72em;margin:2em auto;}table{border-collapse:collapse;margin:1em 0;}"
    "th,td{border:1px solid #bbb;padding:0.25em 0.6em;}td.n{text-align:right;}th{background:#eef;}"
    "img{max-width:100%;}</style>\n";

}  // namespace

std::vector<BenchmarkStatistics> statistics_per_benchmark(const std::vector<EpisodeRecord>& records,
                                                          const ArmCatalog& catalog, const BootstrapOptions& options) {
  std::vector<std::string> order;
  for (const auto& arm : catalog.arms) order.push_back(arm.name);
  std::vector<BenchmarkStatistics> all;
  for (const auto& benchmark : benchmarks_of(records)) {
    const auto of_it = of_benchmark(records, benchmark);
    all.push_back({benchmark, compute_statistics(of_it, order, options),
                   compute_statistics(of_cross_floor(of_it), order, options), cross_floor_counts(of_it)});
  }
  return all;
}

nlohmann::json cross_floor_json(const BenchmarkStatistics& b) {
  nlohmann::json out = to_json(b.cross_floor);
  out["episodes"] = b.counts.cross_floor;
  out["of_episodes"] = b.counts.episodes;
  out["unrecorded"] = b.counts.unrecorded;
  return out;
}

std::string format_tables(const std::vector<BenchmarkStatistics>& statistics, const ArmCatalog& catalog) {
  std::string out = to_text(table_main(statistics, catalog));
  if (const std::string note = cross_floor_note(statistics); !note.empty()) out += note + "\n\n";
  for (const auto& b : statistics) {
    out += "Success rule on " + b.benchmark + ": " + rules_of(b) + "\n\n";
    out += to_text(table_ablation(b, catalog));
    out += to_text(table_failures(b, catalog));
    out += to_text(table_stop_distance(b, catalog));
    out += to_text(table_rates(b, catalog));
    if (const Table recalls = table_recalls(b, catalog); !recalls.rows.empty()) out += to_text(recalls);
  }
  return out;
}

std::string map_path(const std::string& out_dir, const std::string& arm, const std::string& episode_id) {
  return (fs::path(out_dir) / "maps" / sanitize(arm) / (sanitize(episode_id) + ".png")).string();
}

ReportFiles write_report(const std::vector<EpisodeRecord>& records, const ArmCatalog& catalog,
                         const std::string& out_dir, const ReportOptions& options) {
  fs::create_directories(fs::path(out_dir) / "figures");
  ReportFiles files;
  const auto all = statistics_per_benchmark(records, catalog, options.bootstrap);
  const std::string intro =
      "SR, SPL and failure rates in %; Calls, Img and Think per episode. dSR is full's SR minus the arm's on the "
      "episodes both finished (positive: the arm loses), with a paired bootstrap 95% CI (" +
      std::to_string(options.bootstrap.resamples) + " resamples, seed " + std::to_string(options.bootstrap.seed) +
      ") and McNemar's chi-square with continuity correction. Per-class differences sum to dSR. DTS is the mean "
      "distance to success in metres (0 on success, else the geodesic from the end position to the success region of "
      "the benchmark's rule). A near miss is a failed goal STOP within 2 m (2 x the 1 m success distance) of a goal "
      "box on the robot's floor.";
  std::string md = "# fsnav evaluation report\n\n" + intro + "\n\n" + to_markdown(table_main(all, catalog));
  std::string html = "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>fsnav evaluation report</title>" +
                     std::string(kStyle) + "</head><body>\n<h1>fsnav evaluation report</h1>\n<p>" +
                     html_escape(intro) + "</p>\n" + to_html(table_main(all, catalog));
  if (const std::string note = cross_floor_note(all); !note.empty()) {
    md += note + "\n\n";
    html += "<p>" + html_escape(note) + "</p>\n";
  }
  for (const auto& b : all) {
    const std::string rule = "Success rule: " + rules_of(b) + ".";
    md += "## " + b.benchmark + "\n\n" + rule + "\n\n";
    html += "<h2>" + html_escape(b.benchmark) + "</h2>\n<p>" + html_escape(rule) + "</p>\n";
    for (const Table& t : {table_ablation(b, catalog), table_failures(b, catalog), table_stop_distance(b, catalog),
                           table_rates(b, catalog), table_fallbacks(b, catalog)}) {
      md += to_markdown(t);
      html += to_html(t);
    }
    if (const Table recalls = table_recalls(b, catalog); !recalls.rows.empty()) {
      md += to_markdown(recalls);
      html += to_html(recalls);
    }
    if (!options.gnuplot.empty()) {
      const std::string stem = (fs::path(out_dir) / "figures" / sanitize(b.benchmark)).string();
      std::vector<charts::Chart> drawn{
          charts::sr_against_calls(b.statistics, catalog, options.gnuplot, stem + "_sr_vs_calls")};
      // Records older than the end state have no stop distances to draw.
      if (std::any_of(b.statistics.arms.begin(), b.statistics.arms.end(),
                      [](const ArmSummary& s) { return s.dts_episodes > 0; }))
        drawn.push_back(charts::stop_goal_distance(b.statistics, catalog, options.gnuplot, stem + "_stop_distance"));
      if (!b.statistics.comparisons.empty())
        drawn.push_back(
            charts::failure_decomposition(b.statistics, catalog, options.gnuplot, stem + "_failure_decomposition"));
      for (const auto& chart : drawn) {
        if (!chart.ok()) {
          files.warnings.push_back(chart.error);
          continue;
        }
        files.figures.push_back(chart.png);
        const std::string rel = fs::relative(chart.png, out_dir).string();
        md += "![" + rel + "](" + rel + ")\n\n";
        html += "<p><img src=\"" + html_escape(rel) + "\" alt=\"" + html_escape(rel) + "\"></p>\n";
      }
    }
    Table maps = table_maps(b, records, out_dir, options, files.warnings);
    if (maps.rows.empty()) continue;
    html += "<h3>" + html_escape(maps.title) + "</h3>\n<ul>\n";
    for (const auto& row : maps.rows) {
      html += "<li>" + html_escape(row[0] + " (" + row[2] + ", " + row[3] + " steps)");
      for (const auto& [label, path] : map_links(row))
        html += path.empty() ? " - no " + label : " <a href=\"" + html_escape(path) + "\">" + html_escape(label) + "</a>";
      html += "</li>\n";
    }
    html += "</ul>\n";
    for (auto& row : maps.rows) {
      const auto links = map_links(row);
      for (size_t i = 0; i < links.size(); ++i) row[4 + i] = markdown_link(links[i].first, links[i].second);
    }
    md += to_markdown(maps);
  }
  html += "</body></html>\n";
  files.markdown = (fs::path(out_dir) / "report.md").string();
  files.html = (fs::path(out_dir) / "report.html").string();
  std::ofstream(files.markdown) << md;
  std::ofstream(files.html) << html;
  for (const auto& w : files.warnings) spdlog::warn("report: {}", w);
  return files;
}

}  // namespace fsnav::eval
