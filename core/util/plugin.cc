#include "core/util/plugin.h"

#include <dlfcn.h>
#include <unistd.h>

#include <climits>

#include "core/util/error.h"
#include "core/util/file.h"

namespace rivage {

void* OpenPluginSymbol(const std::string& library, const char* symbol, std::string* tried) {
  char self[PATH_MAX];
  const ssize_t len = readlink("/proc/self/exe", self, sizeof(self) - 1);
  const std::string exe = len > 0 ? std::string(self, static_cast<size_t>(len)) : "";
  const std::string dir = exe.substr(0, exe.rfind('/') + 1);
  for (const std::string& candidate :
       {dir + library, dir + "../bin/" + library, dir + "../lib/" + library}) {
    *tried += (tried->empty() ? "" : ", ") + candidate;
    if (!FileExists(candidate)) continue;
    void* handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);  // open for good
    if (handle == nullptr) throw Error(candidate + ": " + dlerror());
    void* entry = dlsym(handle, symbol);
    if (entry == nullptr) throw Error(candidate + ": not a Rivage plugin (no " + symbol + ")");
    return entry;
  }
  return nullptr;
}

}  // namespace rivage
