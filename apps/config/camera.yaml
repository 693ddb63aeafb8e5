# The Girona1000's forward camera (sensor "prosilica" in
# ../shared/reference/girona1000/scenarios/girona1000_vectorial.scn):
# 800 x 600 px, 65 deg horizontal field of view, 10 Hz, mounted on the hull
# origin at xyz 0.5 0 0.35, rpy pi/2 0 pi/2 — the frame `camera` of
# girona1000.urdf. Format: README.md, "uvms_localize".
image: {width: 800, height: 600}

# Square pixels: fx = fy = (800 / 2) / tan(65 deg / 2). Principal point at
# the image centre in OpenCV's convention (pixel centres at integers).
intrinsics: {fx: 627.8742308469962, fy: 627.8742308469962, cx: 399.5, cy: 299.5}

# The simulated camera is an ideal pinhole. For the real camera, calibrate
# (cv::calibrateCamera) and put its k1 k2 p1 p2 k3 here.
distortion: [0.0, 0.0, 0.0, 0.0, 0.0]

# Optical frame in base_link: the hull origin is 0.214 m above base_link
# (girona1000.urdf), so z = 0.35 - 0.214. The rpy turns the optical z
# forward, x to starboard and y down.
extrinsic:
  position: [0.5, 0.0, 0.136]
  rpy: [1.5707963267948966, 0.0, 1.5707963267948966]

# Our tags: tag36h11 printed on plates of the size the pilot structure's
# markers have (0.1875 m boxes in pilot_structure.scn), the printed image
# (10 cells, white margin included) filling the plate, so the black border
# square (8 cells) is 0.15 m.
tag: {family: tag36h11, size: 0.15}

# The driver that delivers the frames on the vehicle (drivers/camera,
# docs/camera.md); the simulator ignores it, and a hardware YAML's `camera`
# section replaces it (girona1000_hw_emulated.yaml: the emulator's stream).
# The forward camera is a GigE Vision camera: the scenario names it
# "prosilica" (Allied Vision's GigE line), the URDF's second camera
# "flir_spinnaker" (FLIR's GenICam SDK), both read through Aravis. Its id
# is not public: the first camera found is opened (put the Aravis id,
# as arv-tool-0.8 lists it, or its IP address in camera_id when there are several).
# rate: the scenario's 10 Hz. latency ESTIMATE: the camera's time stamp is
# latched at the frame's start and the clock mapping keeps the fastest
# frame's delay, so what is left is half an exposure (4 ms for 8 ms), the
# sensor readout (about 4 ms) and the fastest transfer of 480 kB on
# gigabit Ethernet (3.8 ms): 12 ms.
# frame_timeout ESTIMATE: the camera is in fault, and a localization fails,
# once no frame arrived for 1 s: ten frame periods, far above a frame's
# processing on the vision worker (a detection and a fit, tens of ms) and
# the Aravis driver's own two-period wait, short against the localization's
# 3 s minimum collection (localization.yaml).
source: {type: aravis, camera_id: "", rate: 10.0, timestamps: camera, buffers: 4, latency: 0.012,
         frame_timeout: 1.0}
