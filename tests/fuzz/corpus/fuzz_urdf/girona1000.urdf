<?xml version="1.0"?>
<!--
  Girona1000 intervention AUV with an ECA 5E Micro docking arm (4 revolute
  joints + magnet piston) and a Reach Bravo 7 probing arm (6 revolute joints,
  wrist force-torque sensor, cathodic-protection probe).

  Frames follow SNAME/Fossen: base_link is the vehicle body frame, x forward,
  y starboard, z down; the navigation reports its pose. Tool frames (magnet,
  probe tip) have z pointing out of the tool, along the approach direction.

  Sources (read from ../shared/reference, written here by us):
    [XV]  reference/girona1000/urdf/girona1000_vectorial.urdf.xacro
    [XB]  reference/girona1000/urdf/girona1000_vectorial_bravo.urdf.xacro
    [SCN] reference/girona1000/scenarios/girona1000_vectorial.scn
  ECA 5E Micro: no public kinematic data exists in the references; every
  figure of the eca_* elements is our ESTIMATE of a compact 4-axis electric
  arm of that class, to be replaced by measured values on the real vehicle.
  Masses and inertias are ESTIMATES unless a source is given.
-->
<robot name="girona1000">

  <!-- Vehicle body frame (navigation frame). Mass/inertia: ESTIMATE of a
       Girona1000-class hull with payload in air; [SCN] lists 120 kg of
       internal cylinders alone (battery 70, payload 10, port/starboard 20+20). -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <mass value="185.0"/>
      <inertia ixx="18.0" ixy="0" ixz="0" iyy="45.0" iyz="0" izz="48.0"/>
    </inertial>
  </link>

  <!-- Hull reference origin ("Vehicle" in [SCN]): 0.214 m above base_link [XV]. -->
  <link name="hull_origin"/>
  <joint name="base_link_to_hull_origin" type="fixed">
    <parent link="base_link"/>
    <child link="hull_origin"/>
    <origin xyz="0 0 -0.214" rpy="0 0 0"/>
  </joint>

  <!-- Forward camera, optical frame (z along the view axis): [SCN] sensor
       "prosilica", on the hull origin. 800x600, 65 deg HFOV, 10 Hz [SCN]. -->
  <link name="camera"/>
  <joint name="hull_origin_to_camera" type="fixed">
    <parent link="hull_origin"/>
    <child link="camera"/>
    <origin xyz="0.5 0.0 0.35" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>

  <!-- ================= Reach Bravo 7 ================= -->
  <!-- Mount: [SCN] joint VehicleToRB7 = [XB] girona1000_to_bravo. -->
  <link name="bravo_base">
    <inertial><mass value="1.2"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial>
  </link>
  <joint name="hull_origin_to_bravo_base" type="fixed">
    <parent link="hull_origin"/>
    <child link="bravo_base"/>
    <origin xyz="0.7322 -0.1382 0.485" rpy="3.141592653589793 0 -0.175"/>
  </joint>

  <!-- Joint origins, axes and position limits: [SCN] bravo/joint1..6. Velocity
       limits: ESTIMATE (the references give none) of 0.5 rad/s per joint;
       efforts: ESTIMATE. Link masses: ESTIMATE summing to ~7 kg in air. -->
  <link name="bravo_link1">
    <inertial><mass value="1.1"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial>
  </link>
  <joint name="bravo_joint1" type="revolute">
    <parent link="bravo_base"/>
    <child link="bravo_link1"/>
    <origin xyz="0 0 0" rpy="3.141592653589793 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-3.1" upper="3.1" velocity="0.5" effort="20"/>
  </joint>

  <link name="bravo_link2">
    <inertial><origin xyz="0.145 0 0"/><mass value="1.6"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.012" iyz="0" izz="0.012"/></inertial>
  </link>
  <joint name="bravo_joint2" type="revolute">
    <parent link="bravo_link1"/>
    <child link="bravo_link2"/>
    <origin xyz="0.046 0 0.0674" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" velocity="0.5" effort="30"/>
  </joint>

  <link name="bravo_link3">
    <inertial><mass value="1.0"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial>
  </link>
  <joint name="bravo_joint3" type="revolute">
    <parent link="bravo_link2"/>
    <child link="bravo_link3"/>
    <origin xyz="0.2906 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5707963267948966" upper="1.5707963267948966" velocity="0.5" effort="30"/>
  </joint>

  <link name="bravo_link4">
    <inertial><mass value="1.0"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.002" iyz="0" izz="0.002"/></inertial>
  </link>
  <joint name="bravo_joint4" type="revolute">
    <parent link="bravo_link3"/>
    <child link="bravo_link4"/>
    <origin xyz="0.0408 -0.09695 0" rpy="-1.5707963267948966 0 3.141592653589793"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-3.1" upper="3.1" velocity="0.5" effort="10"/>
  </joint>

  <link name="bravo_link5">
    <inertial><mass value="0.8"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="bravo_joint5" type="revolute">
    <parent link="bravo_link4"/>
    <child link="bravo_link5"/>
    <origin xyz="-0.0408 0 0.063" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="0.0" velocity="0.5" effort="10"/>
  </joint>

  <link name="bravo_link6">
    <inertial><mass value="0.7"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
  </link>
  <joint name="bravo_joint6" type="revolute">
    <parent link="bravo_link5"/>
    <child link="bravo_link6"/>
    <origin xyz="0.0408 -0.08863 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" velocity="0.5" effort="5"/>
  </joint>

  <!-- Wrist FT sensor: 0.218 m out along link6 z ([SCN] ee_fix), yawed -pi/2
       as [XB] ft_joint. Range 2000 N / 40 N m, noise 0.25 N / 0.005 N m,
       100 Hz ([SCN] ft_sensor). -->
  <link name="bravo_ft_sensor">
    <inertial><mass value="0.4"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0003"/></inertial>
  </link>
  <joint name="bravo_link6_to_ft_sensor" type="fixed">
    <parent link="bravo_link6"/>
    <child link="bravo_ft_sensor"/>
    <origin xyz="0 0 0.218" rpy="0 0 -1.5707963267948966"/>
  </joint>

  <!-- CP probe body and its tip: [XB] cp_probe_joint and cp_probe_tip_joint.
       The tip frame's z axis is the probe's pointing direction. Tool mass:
       ESTIMATE. -->
  <link name="bravo_probe">
    <inertial><origin xyz="0.06 0 -0.04"/><mass value="0.5"/><inertia ixx="0.0006" ixy="0" ixz="0" iyy="0.0008" iyz="0" izz="0.0006"/></inertial>
  </link>
  <joint name="bravo_ft_sensor_to_probe" type="fixed">
    <parent link="bravo_ft_sensor"/>
    <child link="bravo_probe"/>
    <origin xyz="0 0 0.041" rpy="0 -1.5707963267948966 1.8325957145940461"/>
  </joint>

  <link name="bravo_probe_tip"/>
  <joint name="bravo_probe_to_tip" type="fixed">
    <parent link="bravo_probe"/>
    <child link="bravo_probe_tip"/>
    <origin xyz="0.1126 0 -0.0865" rpy="0 -1.5707963267948966 3.141592653589793"/>
  </joint>

  <!-- ================= ECA 5E Micro (ALL FIGURES ESTIMATES) ================= -->
  <!-- Mounted under the bow on the starboard side, opposite the Bravo (which
       sits at y = -0.138 m), so that the magnet and the probe reach the same
       face of the structure. Slow arm: 0.3 rad/s. -->
  <link name="eca_base">
    <inertial><mass value="2.0"/><inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/></inertial>
  </link>
  <joint name="hull_origin_to_eca_base" type="fixed">
    <parent link="hull_origin"/>
    <child link="eca_base"/>
    <origin xyz="0.70 0.20 0.45" rpy="0 0 0"/>
  </joint>

  <!-- Slew about the body's down axis. -->
  <link name="eca_link1">
    <inertial><mass value="1.5"/><inertia ixx="0.003" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.003"/></inertial>
  </link>
  <joint name="eca_joint1" type="revolute">
    <parent link="eca_base"/>
    <child link="eca_link1"/>
    <origin xyz="0 0 0.05" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.57" upper="1.57" velocity="0.3" effort="60"/>
  </joint>

  <!-- Shoulder pitch; the upper arm points forward (x) at zero. -->
  <link name="eca_link2">
    <inertial><origin xyz="0.15 0 0"/><mass value="2.5"/><inertia ixx="0.004" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.03"/></inertial>
  </link>
  <joint name="eca_joint2" type="revolute">
    <parent link="eca_link1"/>
    <child link="eca_link2"/>
    <origin xyz="0.06 0 0.04" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="0.6" velocity="0.3" effort="80"/>
  </joint>

  <!-- Elbow pitch. -->
  <link name="eca_link3">
    <inertial><origin xyz="0.12 0 0"/><mass value="1.8"/><inertia ixx="0.003" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial>
  </link>
  <joint name="eca_joint3" type="revolute">
    <parent link="eca_link2"/>
    <child link="eca_link3"/>
    <origin xyz="0.30 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-0.6" upper="2.6" velocity="0.3" effort="60"/>
  </joint>

  <!-- Wrist pitch. -->
  <link name="eca_link4">
    <inertial><origin xyz="0.05 0 0"/><mass value="1.0"/><inertia ixx="0.002" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/></inertial>
  </link>
  <joint name="eca_joint4" type="revolute">
    <parent link="eca_link3"/>
    <child link="eca_link4"/>
    <origin xyz="0.25 0 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.8" upper="1.8" velocity="0.3" effort="30"/>
  </joint>

  <!-- Piston sliding the permanent magnet out of its housing along the wrist
       axis: 0 = retracted, 0.08 m = extended. Not part of zeta: it has its own
       position controller. -->
  <link name="eca_piston_rod">
    <inertial><mass value="0.6"/><inertia ixx="0.0005" ixy="0" ixz="0" iyy="0.0005" iyz="0" izz="0.0005"/></inertial>
  </link>
  <joint name="eca_piston" type="prismatic">
    <parent link="eca_link4"/>
    <child link="eca_piston_rod"/>
    <origin xyz="0.10 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.0" upper="0.08" velocity="0.02" effort="200"/>
  </joint>

  <!-- Magnet face, z out of the tool (along the wrist x axis) and x along
       the wrist z axis, which points down when the arm reaches forward: the
       convention of the structure setpoints (libuvms/localization/setpoints.hpp),
       whose roll about the tool axis the 4-DOF arm could not correct. -->
  <link name="eca_magnet"/>
  <joint name="eca_piston_to_magnet" type="fixed">
    <parent link="eca_piston_rod"/>
    <child link="eca_magnet"/>
    <origin xyz="0.05 0 0" rpy="0 -1.5707963267948966 3.141592653589793"/>
  </joint>

</robot>
