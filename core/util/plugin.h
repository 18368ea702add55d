#pragma once

#include <string>

namespace rivage {

// The entry point `symbol` (an `extern "C"` function) of the plugin `library`, a shared
// object beside the running program or in ../bin or ../lib from it (tests run from
// build/tests). Plugins keep heavy dependencies (OpenCV DNN, optflow, ...) out of every
// program's start-up: they load only when first used, and stay loaded. Returns null when the
// plugin is not found (*tried then lists where it looked); throws rivage::Error naming the
// file when it is found but cannot be loaded or lacks `symbol`.
void* OpenPluginSymbol(const std::string& library, const char* symbol, std::string* tried);

}  // namespace rivage
