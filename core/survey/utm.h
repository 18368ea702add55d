#pragma once

namespace rivage {

// WGS84 latitude/longitude (degrees) to UTM easting/northing (metres) in `zone`
// (1..60; 0 picks the zone of the longitude). Accurate to millimetres within a zone
// (Krüger series to 6th order). Returns the zone used.
int LatLonToUtm(double lat_deg, double lon_deg, int zone, double* easting, double* northing);

}  // namespace rivage
