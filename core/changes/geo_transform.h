#pragma once

#include <string>

namespace rivage::changes {

// A projected CRS to WGS84 (longitude, latitude), through PROJ. It lives in a plugin,
// librivage_geo.so beside the programs, loaded on first use (geo.cc): linked into rivage-cli,
// PROJ and what it pulls in (libcurl, GnuTLS, Kerberos, LDAP, libtiff: ~35 shared
// libraries) loaded at every start of every command, `register` included.
class Wgs84Transform {
 public:
  virtual ~Wgs84Transform() = default;
  // (easting, northing) in the source CRS to (longitude, latitude) in degrees.
  virtual void LonLat(double easting, double northing, double* lon, double* lat) const = 0;
};

}  // namespace rivage::changes

// The plugin's one entry point: a transform from `crs` (e.g. "EPSG:32632") to EPSG:4326,
// longitude first; nullptr with *error set when PROJ cannot make it.
extern "C" rivage::changes::Wgs84Transform* RivageOpenWgs84Transform(const char* crs,
                                                                     std::string* error);
