#include "fsnav/common/log.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>

#include <algorithm>
#include <stdexcept>
#include <vector>

namespace fsnav::log {

void init(const std::string& service, const std::string& level, const std::string& file) {
  if (std::find(kLevels.begin(), kLevels.end(), level) == kLevels.end()) {
    std::string allowed;
    for (const auto& l : kLevels) allowed += (allowed.empty() ? "" : ", ") + l;
    throw std::invalid_argument("log level '" + level + "': allowed values are " + allowed);
  }
  const auto parsed = spdlog::level::from_str(level);
  std::vector<spdlog::sink_ptr> sinks{std::make_shared<spdlog::sinks::stderr_color_sink_mt>()};
  if (!file.empty()) sinks.push_back(std::make_shared<spdlog::sinks::basic_file_sink_mt>(file));
  auto logger = std::make_shared<spdlog::logger>(service, sinks.begin(), sinks.end());
  logger->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%n] [%l] %v");
  logger->set_level(parsed);
  logger->flush_on(spdlog::level::info);
  spdlog::set_default_logger(logger);
}

}  // namespace fsnav::log
