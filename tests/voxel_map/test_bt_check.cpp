// check_bt: OctoMap's binary format walked without OctoMap; each kind of damage has its reason.
#include <gtest/gtest.h>

#include "fsnav/voxel_map/bt_check.hpp"

namespace fsnav::voxel_map {
namespace {

std::string header(size_t size, const std::string& id = "OcTree", const std::string& res = "0.1") {
  return "# Octomap OcTree binary file\n# a comment\nid " + id + "\nsize " + std::to_string(size) + "\nres " + res +
         "\ndata\n";
}

// A root with child 0 an inner node whose 8 children are occupied leaves, child 1 a free leaf:
// 1 + 2 + 8 = 11 nodes. Child bits: 01 occupied, 10 free, 11 inner (low bit first).
std::string small_tree() {
  std::string data;
  data += static_cast<char>(0b0000'0111);  // child 0: 11 (inner), child 1: 01 -> bits 2,3 = 1,0: free
  data += static_cast<char>(0);
  data += static_cast<char>(0b1010'1010);  // children 0-3 occupied (bit 2i = 0, bit 2i+1 = 1)
  data += static_cast<char>(0b1010'1010);  // children 4-7 occupied
  return data;
}

std::string error_of(const std::string& bytes) {
  const auto checked = check_bt(bytes);
  return checked ? "no error" : checked.error();
}

TEST(BtCheck, AWholeFileIsAccepted) {
  const auto checked = check_bt(header(11) + small_tree());
  ASSERT_TRUE(checked) << checked.error();
  EXPECT_EQ(checked->size, 11u);
  EXPECT_DOUBLE_EQ(checked->resolution_m, 0.1);
  EXPECT_TRUE(check_bt(header(0))) << "an empty tree has no node bytes";
}

TEST(BtCheck, EachDamageHasItsReason) {
  EXPECT_NE(error_of("hello\n").find("not an OctoMap binary file"), std::string::npos);
  EXPECT_NE(error_of("# Octomap OcTree binary file\nid OcTree\nsize 1\n").find("no 'data' line"), std::string::npos);
  EXPECT_NE(error_of(header(11, "ColorOcTree") + small_tree()).find("id 'ColorOcTree' is not OcTree"),
            std::string::npos);
  EXPECT_NE(error_of(header(11, "OcTree", "-0.1") + small_tree()).find("not positive"), std::string::npos);
  EXPECT_NE(error_of(header(11, "OcTree", "fine") + small_tree()).find("res 'fine' is not a number"),
            std::string::npos);
  const std::string tree = small_tree();
  EXPECT_NE(error_of(header(11) + tree.substr(0, 3)).find("truncated"), std::string::npos);
  EXPECT_NE(error_of(header(12) + tree).find("11 nodes where the header says 12"), std::string::npos);
  EXPECT_NE(error_of(header(11) + tree + "x").find("1 bytes after the last node"), std::string::npos);
}

TEST(BtCheck, ANodeStreamDeeperThanTheTreeIsRefusedBeforeOctoMapWouldRecurse) {
  // Every node says "child 0 is inner": 17 levels of it.
  std::string data;
  for (int level = 0; level < 17; ++level) data += std::string{static_cast<char>(0b11), 0};
  EXPECT_NE(error_of(header(18) + data).find("deeper than 16 levels"), std::string::npos);
}

}  // namespace
}  // namespace fsnav::voxel_map
