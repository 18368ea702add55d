// librivage_geo.so: PROJ behind geo_transform.h. Only PROJ here: the plugin links nothing of
// Rivage's static libraries.
#include <proj.h>

#include "core/changes/geo_transform.h"

namespace rivage::changes {
namespace {

class ProjTransform : public Wgs84Transform {
 public:
  ProjTransform(PJ_CONTEXT* context, PJ* transform) : context_(context), transform_(transform) {}
  ~ProjTransform() override {
    if (transform_ != nullptr) proj_destroy(transform_);
    if (context_ != nullptr) proj_context_destroy(context_);
  }
  void LonLat(double easting, double northing, double* lon, double* lat) const override {
    const PJ_COORD out = proj_trans(transform_, PJ_FWD, proj_coord(easting, northing, 0, 0));
    *lon = out.xy.x;
    *lat = out.xy.y;
  }

 private:
  PJ_CONTEXT* context_;
  PJ* transform_;
};

}  // namespace
}  // namespace rivage::changes

extern "C" rivage::changes::Wgs84Transform* RivageOpenWgs84Transform(const char* crs,
                                                                     std::string* error) {
  PJ_CONTEXT* context = proj_context_create();
  if (context == nullptr) {
    *error = "PROJ cannot create a context";
    return nullptr;
  }
  // Offline: the grids PROJ might fetch are not needed for UTM <-> WGS84.
  proj_context_set_enable_network(context, 0);
  PJ* raw = proj_create_crs_to_crs(context, crs, "EPSG:4326", nullptr);
  if (raw == nullptr) {
    *error = std::string("PROJ cannot convert ") + crs +
             " to EPSG:4326: " + proj_context_errno_string(context, proj_context_errno(context));
    proj_context_destroy(context);
    return nullptr;
  }
  // Longitude first, whatever the CRS's axis order (GeoJSON's order).
  PJ* transform = proj_normalize_for_visualization(context, raw);
  proj_destroy(raw);
  if (transform == nullptr) {
    *error = std::string("PROJ cannot normalise ") + crs;
    proj_context_destroy(context);
    return nullptr;
  }
  return new rivage::changes::ProjTransform(context, transform);
}
