# The forward camera's calibration as the simulator starts from it, in the
# CAMERA.yaml format of drivers/vision/camera_model.hpp. It equals the
# localizer's calibration (../camera.yaml); the true camera is this one with
# the plant's camera.error applied (girona1000_plant.yaml). Edit both files
# to change the calibration itself (e.g. a lens distortion the localizer
# must undistort).
#
# Sources (read from ../shared/reference/girona1000, written here by us):
#   [SCN] scenarios/girona1000_vectorial.scn, sensor "prosilica":
#         800 x 600 px, horizontal_fov 65 deg, 10 Hz, origin rpy (pi/2, 0, pi/2)
#         xyz (0.5, 0, 0.35) on the hull origin, which is 0.214 m above
#         base_link (apps/config/girona1000.urdf, frame "camera").
image: {width: 800, height: 600}
# fx = fy = (800 / 2) / tan(65 deg / 2) = 627.874 px [SCN]; principal point at
# the image centre (OpenCV pixel-centre convention).
intrinsics: {fx: 627.874, fy: 627.874, cx: 399.5, cy: 299.5}
# An ideal lens, as ../camera.yaml assumes.
distortion: [0.0, 0.0, 0.0, 0.0, 0.0]
# Optical frame in base_link: z = 0.35 - 0.214 = 0.136 m [SCN].
extrinsic:
  position: [0.5, 0.0, 0.136]
  rpy: [1.5707963267948966, 0.0, 1.5707963267948966]
# Not used by the simulator (the scenario places and sizes the markers);
# required by the format.
tag: {family: tag36h11, size: 0.15}
