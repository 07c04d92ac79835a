#include "fsnav/eval/audit.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>

namespace fsnav::eval {

namespace fs = std::filesystem;

std::string loop_of_trigger(const std::string& kind) {
  if (kind == "contact_stall" || kind == "no_displacement") return "recovery";
  if (kind == "distant_frontier") return "distant_frontier";
  if (kind == "frontier_exhaustion") return "rescan";
  if (kind == "floor_stall") return "floor_change";
  return "";
}

long LoopAudit::fallback_total() const {
  long total = 0;
  for (const auto& [cause, n] : fallbacks) total += n;
  return total;
}

namespace {

// One episode's triggers of one loop, folded into the loop's totals.
void add_episode(LoopAudit& loop, const std::vector<const episode_log::LoggedTrigger*>& triggers, bool success) {
  if (triggers.empty()) return;
  ++loop.episodes_triggered;
  bool differs = false;
  for (const episode_log::LoggedTrigger* t : triggers) {
    ++loop.triggers;
    loop.calls += static_cast<long>(t->calls);
    loop.image_calls += static_cast<long>(t->image_calls);
    loop.think_s += t->think_s;
    if (t->resolution == "command") {
      ++loop.commands;
      if (t->model_choice != t->base_choice) {
        ++loop.differs;
        differs = true;
        if (t->base_value && t->model_value) {
          loop.value_gap += *t->base_value - *t->model_value;
          ++loop.valued_differs;
        }
      }
    } else if (t->resolution == "fallback") {
      ++loop.fallbacks[t->fallback.empty() ? "unknown" : t->fallback];
    } else {
      ++loop.unanswered;
    }
  }
  if (differs) {
    ++loop.episodes_differ;
    loop.successes_differ += success;
  } else {
    ++loop.episodes_same;
    loop.successes_same += success;
  }
}

std::string per_episode(double total, long episodes) {
  return episodes > 0 ? fmt::format("{:.2f}", total / static_cast<double>(episodes)) : "-";
}

std::string rate(long part, long whole) {
  return whole > 0 ? fmt::format("{:.1f} % ({}/{})", 100.0 * static_cast<double>(part) / static_cast<double>(whole),
                                 part, whole)
                   : "-";
}

std::string causes(const LoopAudit& loop) {
  if (loop.fallbacks.empty()) return "0";
  std::string out = std::to_string(loop.fallback_total()) + " (";
  bool first = true;
  for (const auto& [cause, n] : loop.fallbacks) {
    out += fmt::format("{}{} {}", first ? "" : ", ", cause, n);
    first = false;
  }
  return out + ")";
}

}  // namespace

std::vector<ArmAudit> audit_slow_layer(const std::vector<EpisodeRecord>& records,
                                       const std::vector<EpisodeTriggers>& logs) {
  std::map<std::string, const EpisodeTriggers*> by_key;
  for (const EpisodeTriggers& log : logs) by_key[log.arm + "/" + log.episode_id] = &log;
  std::vector<ArmAudit> arms;
  auto arm_of = [&](const std::string& name) -> ArmAudit& {
    for (ArmAudit& a : arms)
      if (a.arm == name) return a;
    ArmAudit a;
    a.arm = name;
    for (const std::string& loop : kAuditLoops) a.loops.push_back(LoopAudit{loop});
    arms.push_back(std::move(a));
    return arms.back();
  };
  for (const EpisodeRecord& r : records) {
    if (!r.ok()) continue;
    ArmAudit& arm = arm_of(r.arm);
    const auto log = by_key.find(r.key());
    if (log == by_key.end()) {
      ++arm.records_without_log;
      continue;
    }
    ++arm.episodes;
    arm.successes += r.success;
    for (LoopAudit& loop : arm.loops) {
      std::vector<const episode_log::LoggedTrigger*> mine;
      for (const auto& t : log->second->triggers)
        if (loop_of_trigger(t.kind) == loop.loop) mine.push_back(&t);
      add_episode(loop, mine, r.success);
    }
  }
  return arms;
}

std::string format_audit(const std::vector<ArmAudit>& arms) {
  std::string out;
  for (const ArmAudit& arm : arms) {
    out += fmt::format("### {}: {} episodes with a log, SR {}", arm.arm, arm.episodes, rate(arm.successes, arm.episodes));
    if (arm.records_without_log > 0) out += fmt::format(" ({} records without a log left out)", arm.records_without_log);
    out += "\n\n";
    out +=
        "| loop | episodes triggered | triggers/ep | calls/ep | image calls/ep | think s/ep | commands | fallbacks "
        "(cause) | unanswered | model ≠ base | mean value gap | SR, episodes where they differ | SR, triggered, "
        "no difference |\n";
    out += "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const LoopAudit& l : arm.loops) {
      const std::string gap = l.valued_differs > 0 ? fmt::format("{:.3f}", l.value_gap / static_cast<double>(l.valued_differs)) : "-";
      out += fmt::format("| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {} |\n", l.loop,
                         rate(l.episodes_triggered, arm.episodes), per_episode(static_cast<double>(l.triggers), arm.episodes),
                         per_episode(static_cast<double>(l.calls), arm.episodes),
                         per_episode(static_cast<double>(l.image_calls), arm.episodes), per_episode(l.think_s, arm.episodes),
                         l.commands, causes(l), l.unanswered, rate(l.differs, l.commands), gap,
                         rate(l.successes_differ, l.episodes_differ), rate(l.successes_same, l.episodes_same));
    }
    out += "\n";
  }
  return out;
}

std::vector<EpisodeTriggers> read_episode_triggers(const std::string& episodes_dir, std::vector<std::string>& problems) {
  std::vector<EpisodeTriggers> out;
  if (!fs::is_directory(episodes_dir)) {
    problems.push_back(episodes_dir + ": not a directory of episode logs");
    return out;
  }
  std::vector<fs::path> dirs;
  for (const auto& entry : fs::directory_iterator(episodes_dir))
    if (entry.is_directory()) dirs.push_back(entry.path());
  std::sort(dirs.begin(), dirs.end());
  for (const fs::path& dir : dirs) {
    auto log = episode_log::read_episode_log(dir.string());
    if (!log) {
      problems.push_back(log.error());
      continue;
    }
    EpisodeTriggers e;
    e.arm = log->arm;
    const std::string prefix = log->arm + "/";
    e.episode_id = log->episode_id.rfind(prefix, 0) == 0 ? log->episode_id.substr(prefix.size()) : log->episode_id;
    e.triggers = std::move(log->triggers);
    out.push_back(std::move(e));
  }
  return out;
}

}  // namespace fsnav::eval
