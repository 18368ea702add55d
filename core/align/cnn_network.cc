#include "core/align/cnn_network.h"

#include <dlfcn.h>
#include <unistd.h>

#include <climits>

#include "core/util/error.h"
#include "core/util/file.h"

namespace rivage::align {
namespace {

constexpr char kPlugin[] = "librivage_align_cnn.so";

using OpenFn = CnnNetwork* (*)(const CnnNetworkSpec*, std::string*);

// The plugin beside the program, or in ../bin or ../lib from it (tests run from build/tests).
OpenFn LoadPlugin(std::string* tried) {
  static OpenFn open = nullptr;
  if (open) return open;
  char self[PATH_MAX];
  const ssize_t len = readlink("/proc/self/exe", self, sizeof(self) - 1);
  const std::string exe = len > 0 ? std::string(self, static_cast<size_t>(len)) : "";
  const std::string dir = exe.substr(0, exe.rfind('/') + 1);
  for (const std::string& candidate :
       {dir + kPlugin, dir + "../bin/" + kPlugin, dir + "../lib/" + kPlugin}) {
    *tried += (tried->empty() ? "" : ", ") + candidate;
    if (!FileExists(candidate)) continue;
    void* handle = dlopen(candidate.c_str(), RTLD_NOW | RTLD_LOCAL);  // open for good
    if (!handle) throw Error(candidate + ": " + dlerror());
    open = reinterpret_cast<OpenFn>(dlsym(handle, "RivageOpenCnnNetwork"));
    if (!open) throw Error(candidate + ": not Rivage's cnn plugin");
    return open;
  }
  return nullptr;
}

}  // namespace

std::unique_ptr<CnnNetwork> OpenCnnNetwork(const CnnNetworkSpec& spec) {
  if (!FileExists(spec.model)) throw Error(spec.model + ": no such network file");
  if (!spec.weights.empty() && !FileExists(spec.weights))
    throw Error(spec.weights + ": no such weights file");
  std::string tried;
  const OpenFn open = LoadPlugin(&tried);
  if (!open)
    throw Error(std::string("--method cnn: ") + kPlugin + " not found (looked for " + tried + ")");
  std::string error;
  std::unique_ptr<CnnNetwork> net(open(&spec, &error));
  if (!net) throw Error(error);
  return net;
}

}  // namespace rivage::align
