#include "libuvms/navigation/local_tangent_plane.hpp"

#include <cmath>

namespace uvms::navigation {

namespace {

constexpr double kA = 6378137.0;
constexpr double kF = 1.0 / 298.257223563;
constexpr double kE2 = kF * (2.0 - kF);
constexpr double kDeg = 3.14159265358979323846 / 180.0;

Eigen::Vector3d geodeticToEcef(double lat, double lon, double h) noexcept {
  const double s = std::sin(lat);
  const double n = kA / std::sqrt(1.0 - kE2 * s * s);
  return {(n + h) * std::cos(lat) * std::cos(lon), (n + h) * std::cos(lat) * std::sin(lon),
          (n * (1.0 - kE2) + h) * s};
}

}  // namespace

LocalTangentPlane::LocalTangentPlane(double latitude_deg, double longitude_deg,
                                     double height) noexcept {
  const double lat = latitude_deg * kDeg;
  const double lon = longitude_deg * kDeg;
  origin_ecef_ = geodeticToEcef(lat, lon, height);
  const double sl = std::sin(lat), cl = std::cos(lat), so = std::sin(lon), co = std::cos(lon);
  ned_from_ecef_ << -sl * co, -sl * so, cl,  //
      -so, co, 0.0,                          //
      -cl * co, -cl * so, -sl;
}

Eigen::Vector3d LocalTangentPlane::toNed(double latitude_deg, double longitude_deg,
                                         double height) const noexcept {
  return ned_from_ecef_ *
         (geodeticToEcef(latitude_deg * kDeg, longitude_deg * kDeg, height) - origin_ecef_);
}

Eigen::Vector3d LocalTangentPlane::toGeodetic(const Eigen::Vector3d& ned) const noexcept {
  const Eigen::Vector3d ecef = origin_ecef_ + ned_from_ecef_.transpose() * ned;
  // Fixed-point iteration on latitude: a few steps reach 1e-12 rad within
  // kilometres of the surface.
  const double lon = std::atan2(ecef.y(), ecef.x());
  const double p = std::hypot(ecef.x(), ecef.y());
  double lat = std::atan2(ecef.z(), p * (1.0 - kE2));
  double h = 0.0;
  for (int i = 0; i < 6; ++i) {
    const double s = std::sin(lat);
    const double n = kA / std::sqrt(1.0 - kE2 * s * s);
    h = p / std::cos(lat) - n;
    lat = std::atan2(ecef.z(), p * (1.0 - kE2 * n / (n + h)));
  }
  return {lat / kDeg, lon / kDeg, h};
}

}  // namespace uvms::navigation
