#include "tests/support/test_paths.h"

namespace rivage::testing {

std::string SourceDir() { return RIVAGE_SOURCE_DIR; }
std::string BinaryDir() { return RIVAGE_BINARY_DIR; }

}  // namespace rivage::testing
