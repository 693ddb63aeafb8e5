#pragma once

// The scene of the camera stream's test and benchmark: the forward camera of
// camera.yaml 2.5 m from the pilot structure's face (radius 4.5 m) with four
// 0.15 m tags, sliding 2 cm to starboard per frame so that every frame
// differs; contrast loss and blur as the default scenario.

#include <cmath>

#include <Eigen/Geometry>

#include "drivers/sim/marker_renderer.hpp"
#include "tests/drivers/vision/rendered_scene.hpp"

namespace uvms::testing {

struct CameraStreamScene {
  drivers::CameraModel camera = forwardCamera(false);
  drivers::MarkedCylinder structure;
  drivers::RenderOptions options;

  CameraStreamScene() {
    structure.centre = {7.0, 0.0};
    structure.radius = 4.5;
    structure.reference_depth = 3.0;
    structure.markers = {{3, M_PI, 0.0, 0.15},
                         {11, M_PI + 0.07, -0.3, 0.15},
                         {25, M_PI - 0.07, 0.25, 0.15},
                         {140, M_PI + 0.03, 0.4, 0.15}};
    options.attenuation = 0.15;
    options.blur_sigma = 0.8;
  }

  /// The optical frame of frame `k`: z north (towards the face), x east, y down.
  static Eigen::Isometry3d pose(int k) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.linear() << 0, 0, 1, 1, 0, 0, 0, 1, 0;
    p.translation() = Eigen::Vector3d(0.0, -0.3 + 0.02 * k, 3.0);
    return p;
  }
};

}  // namespace uvms::testing
