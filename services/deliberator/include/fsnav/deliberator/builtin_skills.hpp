#pragma once
// The compiled-in skill registry: the fallback for a skills/<name>.md that fails to load.
#include <string>
#include <vector>

namespace fsnav::deliberator {

struct BuiltinSkill {
  std::string name;
  std::string markdown;  // a complete spec, parsed by parse_skill like a file
};

const std::vector<BuiltinSkill>& builtin_skills();

}  // namespace fsnav::deliberator
