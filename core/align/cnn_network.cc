#include "core/align/cnn_network.h"

#include "core/util/error.h"
#include "core/util/file.h"
#include "core/util/plugin.h"

namespace rivage::align {
namespace {

constexpr char kPlugin[] = "librivage_align_cnn.so";

using OpenFn = CnnNetwork* (*)(const CnnNetworkSpec*, std::string*);

OpenFn LoadPlugin(std::string* tried) {
  static OpenFn open = nullptr;
  if (open == nullptr) {
    open = reinterpret_cast<OpenFn>(OpenPluginSymbol(kPlugin, "RivageOpenCnnNetwork", tried));
  }
  return open;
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
