#include "fsnav/deliberator/knowledge_graph.hpp"

#include <algorithm>

namespace fsnav::deliberator {

KnowledgeGraph KnowledgeGraph::load(const Config& config) {
  config.expect_only({"source", "affinity"});
  config.get_string("source");  // where the numbers come from is part of the file's contract
  KnowledgeGraph graph;
  const Config table = config.section("affinity");
  for (const auto& goal : table.keys()) {
    const Config rooms = table.section(goal);
    for (const auto& room : rooms.keys()) graph.affinity_[goal][room] = rooms.get_double(room, 0.0, 1.0);
  }
  if (graph.affinity_.empty()) throw ConfigError(config.source() + ": affinity: no categories");
  return graph;
}

double KnowledgeGraph::affinity(const std::string& goal, const std::string& room) const {
  auto g = affinity_.find(goal);
  if (g == affinity_.end()) return 0.0;
  auto r = g->second.find(room);
  return r == g->second.end() ? 0.0 : r->second;
}

std::vector<std::pair<std::string, double>> KnowledgeGraph::rooms_for(const std::string& goal) const {
  std::vector<std::pair<std::string, double>> out;
  auto g = affinity_.find(goal);
  if (g != affinity_.end()) out.assign(g->second.begin(), g->second.end());
  std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return out;
}

}  // namespace fsnav::deliberator
