#include "core/changes/geo.h"

#include "core/changes/geo_transform.h"
#include "core/util/error.h"
#include "core/util/plugin.h"
#include "core/util/text.h"

namespace rivage::changes {
namespace {

constexpr char kPlugin[] = "librivage_geo.so";

using OpenFn = Wgs84Transform* (*)(const char*, std::string*);

// Opened once, on the first converter (thread-safe static initialisation).
OpenFn LoadPlugin() {
  static const OpenFn open = [] {
    std::string tried;
    const auto fn =
        reinterpret_cast<OpenFn>(OpenPluginSymbol(kPlugin, "RivageOpenWgs84Transform", &tried));
    if (fn == nullptr)
      throw Error(std::string("geo: ") + kPlugin + " not found (looked for " + tried + ")");
    return fn;
  }();
  return open;
}

}  // namespace

struct LocalToWgs84::State {
  std::unique_ptr<Wgs84Transform> transform;
};

LocalToWgs84::LocalToWgs84(const GeoOrigin& origin)
    : state_(std::make_unique<State>()), origin_(origin) {
  if (origin.utm_zone < 1 || origin.utm_zone > 60) {
    throw Error(StringPrintf("geo: UTM zone %d is not 1..60", origin.utm_zone));
  }
  const std::string utm = StringPrintf("EPSG:%d", (origin.north ? 32600 : 32700) + origin.utm_zone);
  std::string error;
  state_->transform.reset(LoadPlugin()(utm.c_str(), &error));
  if (state_->transform == nullptr) throw Error("geo: " + error);
}

LocalToWgs84::~LocalToWgs84() = default;

Eigen::Vector2d LocalToWgs84::LonLat(double x, double y) const {
  Eigen::Vector2d lon_lat;
  state_->transform->LonLat(origin_.easting + x, origin_.northing + y, &lon_lat.x(), &lon_lat.y());
  return lon_lat;
}

}  // namespace rivage::changes
