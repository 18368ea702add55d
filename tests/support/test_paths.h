#pragma once

#include <string>

namespace rivage::testing {

// The source and build trees of this build. Defined in one small object (test_paths.cc) so that
// the tests' own objects carry no absolute path and are shared by ccache across checkouts.
std::string SourceDir();
std::string BinaryDir();

}  // namespace rivage::testing
