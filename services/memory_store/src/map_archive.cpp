#include "fsnav/memory_store/map_archive.hpp"

#include <filesystem>
#include <fstream>
#include <system_error>

#include "fsnav/episode_log/episode_log.hpp"

namespace fsnav::memory_store {

Expected<std::string, std::string> MapArchive::save(const std::string& episode_id,
                                                    const voxel_map::VoxelMap& map) const {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(root_) / episode_log::episode_log_dirname(episode_id);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return unexpected(dir.string() + ": cannot create directory (" + ec.message() + ")");
  const fs::path file = dir / episode_log::kMap3dFile;
  const fs::path partial = dir / (std::string(episode_log::kMap3dFile) + ".partial");
  {
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    out << map.to_bt();
    if (!out.flush()) return unexpected(partial.string() + ": cannot write");
  }
  fs::rename(partial, file, ec);
  if (ec) return unexpected(file.string() + ": cannot rename into place (" + ec.message() + ")");
  return file.string();
}

}  // namespace fsnav::memory_store
