#include "core/changes/geo.h"

#include <proj.h>

#include "core/util/error.h"
#include "core/util/text.h"

namespace rivage::changes {

struct LocalToWgs84::State {
  PJ_CONTEXT* context = nullptr;
  PJ* transform = nullptr;
  ~State() {
    if (transform != nullptr) proj_destroy(transform);
    if (context != nullptr) proj_context_destroy(context);
  }
};

LocalToWgs84::LocalToWgs84(const GeoOrigin& origin)
    : state_(std::make_unique<State>()), origin_(origin) {
  if (origin.utm_zone < 1 || origin.utm_zone > 60) {
    throw Error(StringPrintf("geo: UTM zone %d is not 1..60", origin.utm_zone));
  }
  state_->context = proj_context_create();
  // Offline: the grids PROJ might fetch are not needed for UTM <-> WGS84.
  proj_context_set_enable_network(state_->context, 0);
  const std::string utm = StringPrintf("EPSG:%d", (origin.north ? 32600 : 32700) + origin.utm_zone);
  PJ* raw = proj_create_crs_to_crs(state_->context, utm.c_str(), "EPSG:4326", nullptr);
  if (raw == nullptr) {
    throw Error("geo: PROJ cannot convert " + utm + " to EPSG:4326: " +
                proj_context_errno_string(state_->context, proj_context_errno(state_->context)));
  }
  // Longitude first, whatever the CRS's axis order (GeoJSON's order).
  state_->transform = proj_normalize_for_visualization(state_->context, raw);
  proj_destroy(raw);
  if (state_->transform == nullptr) throw Error("geo: PROJ cannot normalise " + utm);
}

LocalToWgs84::~LocalToWgs84() = default;

Eigen::Vector2d LocalToWgs84::LonLat(double x, double y) const {
  const PJ_COORD in = proj_coord(origin_.easting + x, origin_.northing + y, 0, 0);
  const PJ_COORD out = proj_trans(state_->transform, PJ_FWD, in);
  return {out.xy.x, out.xy.y};
}

}  // namespace rivage::changes
