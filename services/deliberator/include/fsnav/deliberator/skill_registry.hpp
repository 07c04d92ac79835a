#pragma once
// Loads skills/<name>.md for each loop the runtime knows; a file that is missing or fails
// validation is replaced by the compiled-in entry, logged with the reason and counted.
// reload_if_changed() re-reads the folder when a file's mtime changed (no restart).
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "fsnav/deliberator/skill.hpp"

namespace fsnav::deliberator {

struct SkillLoadProblem {
  std::string skill;
  std::string reason;
};

class SkillRegistry {
 public:
  explicit SkillRegistry(std::filesystem::path directory);

  // (Re)loads every skill; returns the problems of this load (each also logged).
  std::vector<SkillLoadProblem> load();
  // Reloads when any skill file appeared, vanished or changed mtime since the last load.
  bool reload_if_changed();

  // The skill dispatched for a trigger; nullptr when no skill lists it.
  const SkillSpec* for_trigger(fsnav_msg_TriggerKind kind) const;
  const SkillSpec* by_name(const std::string& name) const;

  // Built-in entries used, over all loads; and those in use now.
  uint64_t fallbacks_total() const { return fallbacks_total_; }
  size_t fallbacks_now() const;
  uint64_t loads() const { return loads_; }

 private:
  std::map<std::string, std::filesystem::file_time_type> stamps() const;

  std::filesystem::path directory_;
  std::map<std::string, SkillSpec> skills_;
  std::map<std::string, std::filesystem::file_time_type> stamps_;
  uint64_t fallbacks_total_ = 0;
  uint64_t loads_ = 0;
};

}  // namespace fsnav::deliberator
