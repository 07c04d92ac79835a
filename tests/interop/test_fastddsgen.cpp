// idl/fsnav.idl is portable (issue 22): eProsima's fastddsgen (Debian's 2.3) accepts it as
// shipped, without `-cs` (case-sensitive identifiers), and generates the C++ of every topic
// type. fastddsgen refuses a member named like a type in another case (`Pose pose`) and a
// member named after an IDL keyword (`context`). Skipped, saying why, without fastddsgen.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "fsnav/common/process.hpp"
#include "support/config_copy.hpp"
#include "support/temp_dir.hpp"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using fsnav::testing::read_text;

const std::string kFastddsgen = FSNAV_FASTDDSGEN;

TEST(PortableIdl, FastddsgenAcceptsTheIdlAsShipped) {
  if (kFastddsgen.empty())
    GTEST_SKIP() << "fastddsgen was not found when CMake configured (Debian package fastddsgen; scripts/setup "
                    "installs it, then reconfigure)";
  const fsnav::testing::TempDir out;
  fsnav::ProcessSpec spec;
  spec.program = kFastddsgen;
  spec.args = {"-replace", "-d", out.str(), std::string(FSNAV_SOURCE_DIR) + "/idl/fsnav.idl"};
  spec.stdout_file = spec.stderr_file = out.file("fastddsgen.log");
  fsnav::Process generator(spec);
  const auto status = generator.wait(120s);  // a JVM start: seconds
  const std::string log = read_text(out.file("fastddsgen.log"));
  ASSERT_TRUE(status.has_value()) << "fastddsgen did not finish\n" << log;
  EXPECT_EQ(*status, 0) << log;
  // Each refused line is logged as "<file>:<line>:<col>: error: ...".
  EXPECT_EQ(log.find("error"), std::string::npos) << log;
  for (const char* file : {"fsnav.h", "fsnav.cxx", "fsnavPubSubTypes.h", "fsnavPubSubTypes.cxx"})
    EXPECT_TRUE(fs::exists(out.path() / file)) << file << " was not generated\n" << log;
  EXPECT_NE(read_text(out.file("fsnavPubSubTypes.h")).find("class StepTracePubSubType"), std::string::npos);
}

}  // namespace
