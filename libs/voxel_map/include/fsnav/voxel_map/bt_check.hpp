#pragma once
// A structural check of OctoMap's binary OcTree format (.bt), before OctoMap reads it:
// OctoMap's reader trusts its input (a corrupt node stream recurses without a depth limit and
// a truncated one yields a partial tree), so a file is read only after this walk found it whole.
//
// The format (OctoMap's AbstractOccupancyOcTree::writeBinary): the line
// "# Octomap OcTree binary file", comment lines starting with '#', then "id OcTree",
// "size <nodes>", "res <metres>" and "data", each on its own line; then the nodes depth first,
// two bytes each: 2 bits per child (children 0-3, then 4-7), 01 occupied leaf, 10 free leaf,
// 11 inner node (its own two bytes follow, depth first), 00 no child. The tree has 16 levels
// below the root, so a node at depth 16 has no children. "size" counts every node, root included.
#include <cstddef>
#include <string>
#include <string_view>

#include "fsnav/common/expected.hpp"

namespace fsnav::voxel_map {

struct BtHeader {
  std::string id;
  size_t size = 0;        // nodes
  double resolution_m = 0;
  size_t data_offset = 0;  // of the first node byte
};

// The header, or why the bytes are not a whole OcTree file: "not an OctoMap binary file",
// "id '<id>' is not OcTree", "resolution <r> is not positive", "truncated", "node stream deeper
// than 16 levels", "<n> nodes where the header says <m>", "<n> bytes after the last node".
Expected<BtHeader, std::string> check_bt(std::string_view bytes);

}  // namespace fsnav::voxel_map
