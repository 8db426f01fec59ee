<!--
  ObjIK small test scene: the humanoid (pelvis fixed) and the mug on a stand.

  The stand is a fixed pillar whose top is 1.00 m high, 0.35 m in front of
  the pelvis and under the right shoulder's side (y = -0.25); the mug's
  handle points toward the front right. Useful for fast single-object tests
  (reach, hold, carry). DOF: 85 (humanoid) + 6 (mug); actuators: 85.
-->
<mujoco model="objik_mug_only">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.002"/>
  <include file="humanoid_common.xml"/>

  <custom>
    <!-- stand top height [m] -->
    <numeric name="objik_stand_height" data="1.00"/>
  </custom>

  <asset>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512" rgb1="0.32 0.36 0.40" rgb2="0.26 0.29 0.33"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.05"/>
  </asset>

  <worldbody>
    <light name="key" pos="1.5 -1.0 3.0" dir="-0.5 0.3 -1" directional="true" diffuse="0.7 0.7 0.7"/>
    <geom name="floor" type="plane" size="5 5 0.1" material="grid"/>
    <camera name="overview" pos="2.2 -1.9 2.2" xyaxes="0.698 0.716 0 -0.305 0.297 0.905"/>

    <body name="pelvis" pos="0 0 0.96" childclass="humanoid">
      <include file="humanoid_body.xml"/>
    </body>

    <!-- the stand: static (no joint) -->
    <body name="stand" pos="0.35 -0.25 0">
      <geom name="stand_foot" type="box" pos="0 0 0.01" size="0.12 0.12 0.01" rgba="0.3 0.3 0.32 1"/>
      <geom name="stand_post" type="box" pos="0 0 0.5" size="0.025 0.025 0.48" rgba="0.3 0.3 0.32 1"/>
      <geom name="stand_top" type="box" pos="0 0 0.99" size="0.07 0.07 0.01" friction="0.5 0.005 0.0001" rgba="0.45 0.45 0.48 1"/>
    </body>

    <body name="mug" pos="0.35 -0.25 1.0485" euler="0 0 -30">
      <include file="objects/mug.xml"/>
    </body>
  </worldbody>
</mujoco>
