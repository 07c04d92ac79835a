// The .bt structural check (bt_check.hpp), written from the format, without OctoMap.
#include "fsnav/voxel_map/bt_check.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>

namespace fsnav::voxel_map {

namespace {

constexpr std::string_view kFileHeader = "# Octomap OcTree binary file";
constexpr int kTreeDepth = 16;

// The next line of `bytes` from `offset` (without its '\n'), advancing `offset` past it.
bool next_line(std::string_view bytes, size_t& offset, std::string_view& line) {
  if (offset >= bytes.size()) return false;
  const size_t end = bytes.find('\n', offset);
  if (end == std::string_view::npos) return false;  // the header's lines all end in '\n'
  line = bytes.substr(offset, end - offset);
  offset = end + 1;
  return true;
}

std::string_view value_after(std::string_view line, std::string_view key) {
  std::string_view rest = line.substr(key.size());
  while (!rest.empty() && (rest.front() == ' ' || rest.front() == '\t')) rest.remove_prefix(1);
  while (!rest.empty() && (rest.back() == ' ' || rest.back() == '\r')) rest.remove_suffix(1);
  return rest;
}

Expected<BtHeader, std::string> read_header(std::string_view bytes) {
  size_t offset = 0;
  std::string_view line;
  if (!next_line(bytes, offset, line) || line.substr(0, kFileHeader.size()) != kFileHeader) {
    return unexpected(std::string("not an OctoMap binary file (no '") + std::string(kFileHeader) + "' line)");
  }
  BtHeader header;
  bool has_size = false, has_res = false;
  while (next_line(bytes, offset, line)) {
    if (line.empty() || line.front() == '#') continue;
    if (line.substr(0, 4) == "data") {
      if (header.id.empty() || !has_size || !has_res) return unexpected(std::string("header lacks id, size or res"));
      header.data_offset = offset;
      return header;
    }
    if (line.substr(0, 3) == "id ") {
      header.id = std::string(value_after(line, "id "));
    } else if (line.substr(0, 5) == "size ") {
      const std::string_view v = value_after(line, "size ");
      if (std::from_chars(v.data(), v.data() + v.size(), header.size).ec != std::errc{})
        return unexpected("size '" + std::string(v) + "' is not a node count");
      has_size = true;
    } else if (line.substr(0, 4) == "res ") {
      const std::string v(value_after(line, "res "));
      char* end = nullptr;
      header.resolution_m = std::strtod(v.c_str(), &end);
      if (end == v.c_str()) return unexpected("res '" + v + "' is not a number");
      has_res = true;
    } else {
      return unexpected("unknown header line '" + std::string(line.substr(0, 40)) + "'");
    }
  }
  return unexpected(std::string("truncated in the header (no 'data' line)"));
}

// Walks one node's subtree depth first from `offset`; counts its nodes into `nodes`.
// Returns an error, or empty.
std::string walk(std::string_view data, size_t& offset, int depth, size_t& nodes) {
  if (offset + 2 > data.size()) return "truncated: the node stream ends after " + std::to_string(nodes) + " nodes";
  const auto low = static_cast<unsigned char>(data[offset]), high = static_cast<unsigned char>(data[offset + 1]);
  offset += 2;
  bool inner[8] = {};
  for (int child = 0; child < 8; ++child) {
    const unsigned bits = ((child < 4 ? low : high) >> (2 * (child % 4))) & 3u;
    if (bits == 0) continue;
    ++nodes;
    inner[child] = bits == 3;
    if (inner[child] && depth + 1 >= kTreeDepth) return "node stream deeper than 16 levels";
  }
  for (int child = 0; child < 8; ++child) {
    if (!inner[child]) continue;
    if (std::string problem = walk(data, offset, depth + 1, nodes); !problem.empty()) return problem;
  }
  return {};
}

}  // namespace

Expected<BtHeader, std::string> check_bt(std::string_view bytes) {
  auto header = read_header(bytes);
  if (!header) return header;
  if (header->id != "OcTree") return unexpected("id '" + header->id + "' is not OcTree");
  if (!std::isfinite(header->resolution_m) || header->resolution_m <= 0)
    return unexpected("resolution " + std::to_string(header->resolution_m) + " is not positive");
  const std::string_view data = bytes.substr(header->data_offset);
  size_t offset = 0, nodes = 0;
  if (header->size > 0) {
    nodes = 1;  // the root
    if (std::string problem = walk(data, offset, 0, nodes); !problem.empty()) return unexpected(problem);
  }
  if (nodes != header->size)
    return unexpected(std::to_string(nodes) + " nodes where the header says " + std::to_string(header->size));
  if (offset != data.size()) return unexpected(std::to_string(data.size() - offset) + " bytes after the last node");
  return header;
}

}  // namespace fsnav::voxel_map
