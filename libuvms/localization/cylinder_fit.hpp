#pragma once

// The structure as a vertical cylinder of known radius fitted to the trusted
// markers (eq. 5 of the paper): minimize sum_i rho(f_i(c)^2) with
// f_i(c) = r - ||c_xy - a_i,xy||, by Ceres with a robust loss rho, starting
// from an algebraic (Kasa) circle fit moved to the known radius. Markers
// whose residual stays beyond the outlier threshold are dropped one at a
// time and the fit repeated. Depth is referenced to the topmost marker.
//
// A failure is reported, never a guess: fewer than three trusted markers,
// markers nearly on a line (then the data cannot tell on which side of the
// line the axis is), no convergence, a residual beyond tolerance, or an axis
// in front of the markers (their measured normals, which point out of the
// structure towards the camera that saw them, point at it).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "libuvms/common/nodiscard.hpp"
#include "libuvms/config/config_node.hpp"
#include "libuvms/localization/marker_map.hpp"

namespace uvms {

/// Robust loss applied to the residuals (Ceres' HuberLoss or CauchyLoss).
enum class RobustLoss { kHuber, kCauchy };

/// The known structure and the fit's tolerances, the `cylinder` section.
struct CylinderFitConfig {
  double radius = 0.0;  ///< [m] known radius of the structure
  RobustLoss loss = RobustLoss::kCauchy;
  double loss_scale = 0.05;         ///< [m] residual where the loss stops being quadratic
  double outlier_threshold = 0.10;  ///< [m] |f_i| beyond which a marker is dropped
  double max_residual_rms = 0.03;   ///< [m] fit rejected above
  /// [m] the markers must stray at least this far from their best-fit line
  /// (in the horizontal plane); below, they are "nearly collinear".
  double min_line_deviation = 0.01;
};

/// Reads the `cylinder` section (`radius` required, the rest optional).
CylinderFitConfig loadCylinderFitConfig(const ConfigNode& node);

/// Outcome of a fit.
enum class UVMS_NODISCARD CylinderFitStatus {
  kOk,
  kTooFewMarkers,
  kCollinear,
  kNoConvergence,
  kResidualTooLarge,
  kWrongSide,
  kInvalidInput,
};

/// Machine-readable name ("ok", "too_few_markers", "collinear",
/// "no_convergence", "residual_too_large", "wrong_side", "invalid_input").
const char* toString(CylinderFitStatus status) noexcept;

/// The fitted structure. Structure coordinates (see setpoints.hpp) have
/// their origin on the axis at `top_depth` and angle 0 towards the
/// reference (topmost) marker.
struct [[nodiscard]] CylinderFit {
  CylinderFitStatus status = CylinderFitStatus::kInvalidInput;
  std::string message;  ///< why it failed, with the numbers; empty when ok
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< [m] NED x, y of the axis
  double radius = 0.0;                               ///< [m] the known radius used
  double top_depth = 0.0;                            ///< [m] NED z of the topmost inlier marker
  int reference_id = -1;                             ///< that marker's ID
  double reference_angle = 0.0;  ///< [rad] NED heading from the axis to that marker
  /// [m^2] covariance of `centre`, (J^T J)^-1 scaled by the residual
  /// variance sum f_i^2 / (n - 2).
  Eigen::Matrix2d covariance = Eigen::Matrix2d::Zero();
  double residual_rms = 0.0;  ///< [m] over the inliers
  std::vector<int> inlier_ids;
  std::vector<int> outlier_ids;
  int iterations = 0;  ///< Ceres iterations, all refits together

  bool ok() const noexcept { return status == CylinderFitStatus::kOk; }
};

/// Fits the cylinder to the markers with `trusted` set (the others are
/// ignored). Markers with a zero `normal` take no part in the side check. Throws
/// std::invalid_argument only for a non-positive radius in `config`; every data problem is a
/// status.
[[nodiscard]] CylinderFit fitCylinder(const std::vector<MarkerEstimate>& markers,
                                      const CylinderFitConfig& config);

}  // namespace uvms
