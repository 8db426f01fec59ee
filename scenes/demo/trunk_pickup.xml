<!--
  Demo scenario "trunk_pickup" (issue 4 §4): the character bends down into
  a car's trunk (the bend_down clip: spine, hips and knees) while the right
  hand grabs a parcel lying on the trunk floor (one-hand box grip, SPEC §4;
  the shoulder moves during the reach, SPEC §8), then stands up with it in
  the carry pose (CARRY under the carry clip).
  Script: trunk_pickup.script.
  Character: the fixed humanoid at the origin, facing +x (humanoid_common.xml
  / humanoid_body.xml, 85 hinges, 85 motors).
  The car's rear (static): bumper x 0.32 .. 0.42 m, top 0.60 m; trunk floor
  from x = 0.42 m, top 0.62 m; side walls at y = +-0.55 m. The parcel
  (objects/parcel.xml, 0.32 x 0.24 x 0.08 m) stands on its end on the
  floor at the trunk's edge (its long edge up, its thin side across),
  centre (0.54, -0.20, 0.78): the one-hand box grip on its near face has
  the fingers pointing down, as the bent-over arm hangs (lying flat, the
  grip asks for more wrist extension than the range and the palm ends
  70 mm off).
  DOF: 85 + 6 (parcel); actuators: 85.
-->
<mujoco model="objik_demo_trunk_pickup">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.002"/>
  <include file="../humanoid_common.xml"/>

  <custom>
    <numeric name="objik_trunk_floor" data="0.62"/>
  </custom>

  <statistic center="0.4 -0.1 0.9" extent="1.6"/>

  <asset>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512" rgb1="0.32 0.36 0.40" rgb2="0.26 0.29 0.33"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.05"/>
    <material name="paint" rgba="0.55 0.12 0.12 1"/>
    <material name="carpet" rgba="0.15 0.15 0.16 1"/>
  </asset>

  <worldbody>
    <light name="key" pos="1.5 -1.0 3.0" dir="-0.5 0.3 -1" directional="true" diffuse="0.7 0.7 0.7"/>
    <geom name="floor" type="plane" size="5 5 0.1" material="grid"/>
    <camera name="overview" pos="1.9 -1.6 1.9" xyaxes="0.645 0.764 0 -0.34 0.287 0.895"/>

    <body name="pelvis" pos="0 0 0.96" childclass="humanoid">
      <include file="../humanoid_body.xml"/>
    </body>

    <!-- the car's rear (static): bumper, trunk floor, side walls, seat back -->
    <body name="car" pos="0 0 0">
      <geom name="bumper" type="box" pos="0.37 0 0.475" size="0.05 0.60 0.125" material="paint"/>
      <geom name="car_body" type="box" pos="0.86 0 0.35" size="0.44 0.60 0.25" material="paint"/>
      <geom name="trunk_floor" type="box" pos="0.86 0 0.61" size="0.44 0.55 0.01" material="carpet"/>
      <geom name="trunk_wall_r" type="box" pos="0.86 -0.575 0.80" size="0.44 0.025 0.20" material="paint"/>
      <geom name="trunk_wall_l" type="box" pos="0.86 0.575 0.80" size="0.44 0.025 0.20" material="paint"/>
      <geom name="seat_back" type="box" pos="1.28 0 0.85" size="0.02 0.55 0.25" material="carpet"/>
    </body>

    <body name="parcel" pos="0.54 -0.20 0.78" quat="0.5 -0.5 -0.5 -0.5">
      <include file="../objects/parcel.xml"/>
    </body>
  </worldbody>
</mujoco>
