<!--
  Demo scenario "teapot_steady" (issue 4 §4): the right hand grabs the
  teapot's handle (cylinder primitive) on a stand and carries it with
  CARRY_STEADY under the carry clip: the pot keeps its rotation except about
  the character's up axis (it must not tilt by 2 deg or more).
  Script: teapot_steady.script.
  Character: the fixed humanoid at the origin, facing +x (humanoid_common.xml
  / humanoid_body.xml, 85 hinges, 85 motors).
  Stand (a high shelf) top 1.15 m at (0.36, -0.30); the teapot turned -30 deg about z, so
  its handle points toward the front right.
  DOF: 85 + 6 (teapot); actuators: 85.
-->
<mujoco model="objik_demo_teapot_steady">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.002"/>
  <include file="../humanoid_common.xml"/>

  <custom>
    <numeric name="objik_stand_height" data="1.15"/>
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

    <!-- a stand (static): top 1.15 m high -->
    <body name="stand" pos="0.36 -0.3 0">
      <geom name="stand_foot" type="box" pos="0 0 0.01" size="0.15 0.15 0.01" material="wood"/>
      <geom name="stand_post" type="box" pos="0 0 0.575" size="0.025 0.025 0.555" material="wood"/>
      <geom name="stand_top" type="box" pos="0 0 1.14" size="0.07 0.07 0.01" material="wood" friction="0.6 0.005 0.0001"/>
    </body>

    <body name="teapot" pos="0.36 -0.3 1.211" euler="0 0 -30">
      <include file="../objects/teapot.xml"/>
    </body>
  </worldbody>
</mujoco>
