#pragma once
// Logging through spdlog: one line per event, to stderr and optionally to a file.
#include <spdlog/spdlog.h>

#include <string>

namespace fsnav::log {

// Sets the process-wide logger: pattern "[time] [service] [level] message".
// `level` is one of trace, debug, info, warn, error; `file` may be empty.
// Throws std::invalid_argument naming the level when it is unknown.
void init(const std::string& service, const std::string& level, const std::string& file = "");

}  // namespace fsnav::log
