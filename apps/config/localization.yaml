# Structure localization: AprilTag detection, marker map, cylinder fit and
# setpoints (uvms_localize and the mission's LocalizeStructure). Every key
# is documented in the header named beside its section.

# drivers/vision/tag_detector.hpp (libapriltag's parameters). Decimation 2
# reads our 0.15 m tags to about 5 m head-on at 800 x 600.
detector:
  threads: 1
  quad_decimate: 2.0
  quad_sigma: 0.0
  refine_edges: true
  decode_sharpening: 0.25
  max_hamming: 1

# libuvms/localization/marker_map.hpp
marker_map:
  min_decision_margin: 30.0
  max_reprojection_error: 1.5   # [px]
  max_range: 5.0                # [m]
  outlier_distance: 0.15        # [m]
  min_observations: 5
  min_inlier_fraction: 0.6
  max_spread: 0.05              # [m]
  max_observations: 500

# libuvms/localization/cylinder_fit.hpp. Radius of the pilot structure of
# the paper's tank (../shared/reference/girona1000/scenarios/pilot_structure.scn).
cylinder:
  radius: 4.5                   # [m]
  loss: cauchy
  loss_scale: 0.05              # [m]
  outlier_threshold: 0.10       # [m]
  max_residual_rms: 0.03        # [m]
  min_line_deviation: 0.01      # [m]

# libuvms/localization/setpoints.hpp: angle [rad] from the topmost marker's
# direction (clockwise seen from above), height [m] above that marker. The
# pilot structure's markers sit 1.1 m apart vertically; the attach point is
# 0.6 m below the top marker, the six probe points a 3 x 2 grid beside it,
# on the Bravo's side (positive angles are to port of a vehicle facing the
# structure, where the Bravo is: 0.21 m to port of the ECA in
# girona1000.urdf): 0.20 m and 0.41 m from the attach point around the
# cylinder (4.5 m x 0.045 and x 0.09 rad), 0.15 m above, level with and
# below it — within the Bravo's reach while docked.
setpoints:
  attach: {angle: 0.0, height: -0.6}
  attach_inset: 0.02            # [m]
  # [m] 1 cm inside the surface: contact is sure, and the touch's position
  # tolerance (GoToCompliantPose, 3 cm from this target) stays attainable.
  probe_inset: 0.01
  probes:                       # in probing order: down the near column, up the far one
    - {angle: 0.045, height: -0.45}
    - {angle: 0.045, height: -0.60}
    - {angle: 0.045, height: -0.75}
    - {angle: 0.09, height: -0.75}
    - {angle: 0.09, height: -0.60}
    - {angle: 0.09, height: -0.45}

# Mission collection (mission/runtime/localizer_config.hpp): images for at
# least 3 s (30 frames at 10 Hz) and until the three markers are trusted;
# failure after 45 s (the LocalizeStructure node times out at 60 s).
collection:
  min_duration: 3.0
  min_trusted_markers: 3
  max_duration: 45.0
