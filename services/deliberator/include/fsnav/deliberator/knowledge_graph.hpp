#pragma once
// The fixed category–room knowledge graph (config/knowledge_graph.yaml): how likely a goal
// category is to be found in a room type. Read once; the loops only look numbers up.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "fsnav/common/config.hpp"

namespace fsnav::deliberator {

class KnowledgeGraph {
 public:
  KnowledgeGraph() = default;
  // Validates every affinity in [0, 1]; the error names the file and the key.
  static KnowledgeGraph load(const Config& config);

  // 0 for a pair the graph does not hold.
  double affinity(const std::string& goal, const std::string& room) const;
  // The goal's rooms, highest affinity first.
  std::vector<std::pair<std::string, double>> rooms_for(const std::string& goal) const;
  bool knows(const std::string& goal) const { return affinity_.count(goal) > 0; }

 private:
  std::map<std::string, std::map<std::string, double>> affinity_;
};

}  // namespace fsnav::deliberator
