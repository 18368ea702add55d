#include "core/survey/utm.h"

#include <cmath>

namespace rivage {

int LatLonToUtm(double lat_deg, double lon_deg, int zone, double* easting, double* northing) {
  if (zone <= 0) zone = static_cast<int>(std::floor((lon_deg + 180.0) / 6.0)) + 1;
  constexpr double a = 6378137.0;
  constexpr double f = 1.0 / 298.257223563;
  constexpr double k0 = 0.9996;
  const double n = f / (2.0 - f);
  const double A = a / (1.0 + n) * (1.0 + n * n / 4.0 + n * n * n * n / 64.0);
  const double alpha[3] = {n / 2.0 - 2.0 / 3.0 * n * n + 5.0 / 16.0 * n * n * n,
                           13.0 / 48.0 * n * n - 3.0 / 5.0 * n * n * n, 61.0 / 240.0 * n * n * n};
  const double lat = lat_deg * M_PI / 180.0;
  const double lon0 = ((zone - 1) * 6 - 180 + 3) * M_PI / 180.0;
  const double dlon = lon_deg * M_PI / 180.0 - lon0;
  const double e = std::sqrt(f * (2.0 - f));
  const double t = std::sinh(std::atanh(std::sin(lat)) - e * std::atanh(e * std::sin(lat)));
  const double xi = std::atan2(t, std::cos(dlon));
  const double eta = std::atanh(std::sin(dlon) / std::sqrt(1.0 + t * t));
  double x = eta, y = xi;
  for (int j = 1; j <= 3; ++j) {
    x += alpha[j - 1] * std::cos(2.0 * j * xi) * std::sinh(2.0 * j * eta);
    y += alpha[j - 1] * std::sin(2.0 * j * xi) * std::cosh(2.0 * j * eta);
  }
  *easting = 500000.0 + k0 * A * x;
  *northing = k0 * A * y + (lat < 0 ? 10000000.0 : 0.0);
  return zone;
}

}  // namespace rivage
