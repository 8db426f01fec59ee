<!--
  Demo scenario "crate_two_hand" (issue 4 §4): the crate is wider than the
  hand span (box primitive, shortest edge 0.30 m > 1.5 x hand length), so
  both hands go flat on its +-y faces (arm BOTH), then CARRY with BOTH arms
  places it in front of the chest, the line between the contacts along the
  shoulder line.
  Script: crate_two_hand.script.
  Character: the fixed humanoid at the origin, facing +x (humanoid_common.xml
  / humanoid_body.xml, 85 hinges, 85 motors).
  Table (a counter) top 0.95 m, near edge x = 0.25; the crate
  (objects/crate.xml, 0.32 x 0.45 x 0.30 m) centred at (0.42, 0) on it,
  its side faces' centres 1.10 m high: there the flat hands' SPEC §4 grip
  (fingers forward, thumbs up) is within the wrists' range (on a 0.90 m
  table it asks for more radial deviation than the wrist's 20 deg, and
  the palms end 12 mm off their contacts).
  DOF: 85 + 6 (crate); actuators: 85.
-->
<mujoco model="objik_demo_crate_two_hand">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.002"/>
  <include file="../humanoid_common.xml"/>

  <custom>
    <numeric name="objik_table_height" data="0.95"/>
  </custom>

  <statistic center="0.3 -0.1 1.0" extent="1.4"/>

  <asset>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512" rgb1="0.32 0.36 0.40" rgb2="0.26 0.29 0.33"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.05"/>
    <material name="wood" rgba="0.55 0.38 0.22 1"/>
  </asset>

  <worldbody>
    <light name="key" pos="1.5 -1.0 3.0" dir="-0.5 0.3 -1" directional="true" diffuse="0.7 0.7 0.7"/>
    <geom name="floor" type="plane" size="5 5 0.1" material="grid"/>
    <camera name="overview" pos="1.9 -1.6 1.9" xyaxes="0.645 0.764 0 -0.34 0.287 0.895"/>

    <body name="pelvis" pos="0 0 0.96" childclass="humanoid">
      <include file="../humanoid_body.xml"/>
    </body>

    <!-- the table (static): top 0.95 m (a counter), near edge x = 0.25 -->
    <body name="table" pos="0.55 0 0">
      <geom name="table_top" type="box" pos="0 0 0.93" size="0.30 0.60 0.02" material="wood" friction="0.5 0.005 0.0001"/>
      <geom name="table_leg_fr" type="box" pos="-0.26 -0.56 0.455" size="0.025 0.025 0.455" material="wood"/>
      <geom name="table_leg_fl" type="box" pos="-0.26 0.56 0.455" size="0.025 0.025 0.455" material="wood"/>
      <geom name="table_leg_br" type="box" pos="0.26 -0.56 0.455" size="0.025 0.025 0.455" material="wood"/>
      <geom name="table_leg_bl" type="box" pos="0.26 0.56 0.455" size="0.025 0.025 0.455" material="wood"/>
    </body>

    <body name="crate" pos="0.42 0 1.10">
      <include file="../objects/crate.xml"/>
    </body>
  </worldbody>
</mujoco>
