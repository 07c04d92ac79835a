#pragma once
// Logging through spdlog: one line per event, to stderr and optionally to a file.
#include <spdlog/spdlog.h>

#include <string>
#include <vector>

namespace fsnav::log {

// The levels --log-level allows, in rising order; every executable's flag checks its value
// against this list (so "warning" or "critical", which spdlog would also read, are refused).
inline const std::vector<std::string> kLevels{"trace", "debug", "info", "warn", "error", "off"};

// Sets the process-wide logger: pattern "[time] [service] [level] message".
// `level` is one of kLevels; `file` may be empty.
// Throws std::invalid_argument naming the level and the allowed ones when it is not one.
void init(const std::string& service, const std::string& level, const std::string& file = "");

}  // namespace fsnav::log
