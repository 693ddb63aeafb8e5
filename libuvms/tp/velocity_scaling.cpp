#include "libuvms/tp/velocity_scaling.hpp"

#include <algorithm>
#include <cmath>

#include "libuvms/common/assert.hpp"

namespace uvms {

double scaleIntoLimits(VelocityVector& zeta, const VelocityVector& limits) noexcept {
  UVMS_ASSERT(zeta.size() == limits.size());
  double scale = 1.0;
  for (Eigen::Index i = 0; i < zeta.size(); ++i) {
    const double magnitude = std::abs(zeta[i]);
    if (magnitude * scale > limits[i]) {
      scale = limits[i] / magnitude;
    }
  }
  if (scale < 1.0) {
    zeta *= scale;
  }
  return scale;
}

}  // namespace uvms
