#pragma once
// The eval tests' temp folders and text files: the shared test support, in this namespace.
#include "support/config_copy.hpp"
#include "support/temp_dir.hpp"

namespace fsnav::eval::testing {

using fsnav::testing::read_text;
using fsnav::testing::TempDir;
using fsnav::testing::write_text;

}  // namespace fsnav::eval::testing
