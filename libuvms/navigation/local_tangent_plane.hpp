#pragma once

// GPS latitude/longitude to the filter's local NED frame: the tangent plane
// of the WGS84 ellipsoid at a fixed origin (where the dive starts), exact
// through ECEF, so a fix 1 km away is still placed to the millimetre.

#include <Eigen/Core>

namespace uvms::navigation {

/// A fixed NED frame on the WGS84 ellipsoid (NIMA TR8350.2: a = 6378137 m,
/// f = 1 / 298.257223563).
class LocalTangentPlane {
 public:
  /// Origin latitude and longitude [deg], height above the ellipsoid [m].
  LocalTangentPlane(double latitude_deg, double longitude_deg, double height = 0.0) noexcept;

  /// NED [m] of a geodetic point (latitude, longitude [deg], height [m]).
  Eigen::Vector3d toNed(double latitude_deg, double longitude_deg,
                        double height = 0.0) const noexcept;
  /// The geodetic point (latitude, longitude [deg], height [m]) of NED [m].
  Eigen::Vector3d toGeodetic(const Eigen::Vector3d& ned) const noexcept;

 private:
  Eigen::Vector3d origin_ecef_;
  Eigen::Matrix3d ned_from_ecef_;
};

}  // namespace uvms::navigation
