#include "libuvms/navigation/local_tangent_plane.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace uvms::navigation {
namespace {

constexpr double kA = 6378137.0;          // WGS84 semi-major axis [m]
constexpr double kE2 = 6.69437999014e-3;  // WGS84 first eccentricity squared

TEST(LocalTangentPlane, SmallOffsetsMatchTheEllipsoidsRadiiOfCurvature) {
  // Near the origin, north = M dlat and east = N cos(lat) dlon, with the
  // meridian radius M = a (1 - e2) / (1 - e2 sin^2)^1.5 and the prime
  // vertical radius N = a / sqrt(1 - e2 sin^2) (textbook geodesy).
  const double lat0 = 41.98, lon0 = 2.82;  // Girona
  const LocalTangentPlane ltp(lat0, lon0);
  const double s = std::sin(lat0 * M_PI / 180.0);
  const double m = kA * (1.0 - kE2) / std::pow(1.0 - kE2 * s * s, 1.5);
  const double n = kA / std::sqrt(1.0 - kE2 * s * s);
  const double d = 1e-4;  // deg, about 11 m
  const Eigen::Vector3d north = ltp.toNed(lat0 + d, lon0);
  EXPECT_NEAR(north.x(), m * d * M_PI / 180.0, 1e-3);
  EXPECT_NEAR(north.y(), 0.0, 1e-6);
  const Eigen::Vector3d east = ltp.toNed(lat0, lon0 + d);
  EXPECT_NEAR(east.y(), n * std::cos(lat0 * M_PI / 180.0) * d * M_PI / 180.0, 1e-3);
  // The plane is tangent: 11 m away the surface has dropped by d^2 / 2R.
  EXPECT_NEAR(east.z(), east.y() * east.y() / (2.0 * n), 1e-4);
  const Eigen::Vector3d up = ltp.toNed(lat0, lon0, 5.0);
  EXPECT_NEAR(up.z(), -5.0, 1e-9);
}

TEST(LocalTangentPlane, RoundTripsKilometresAway) {
  const LocalTangentPlane ltp(41.98, 2.82, 10.0);
  const Eigen::Vector3d ned(1234.5, -2345.6, 12.3);
  const Eigen::Vector3d geo = ltp.toGeodetic(ned);
  EXPECT_TRUE(ltp.toNed(geo.x(), geo.y(), geo.z()).isApprox(ned, 1e-9));
}

}  // namespace
}  // namespace uvms::navigation
