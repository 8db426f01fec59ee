<!--
  Demo scenario "throw" (issue 4 §4, SPEC §9): the right hand picks up the
  ball from a stand, CARRY places it in the hand while the throw clip plays,
  and the release at the clip's release point hands the hand's velocity to
  the ball (IKStopCarrying): it flies and lands on the floor where its
  release position and velocity say (no air drag in MuJoCo).
  Script: throw.script.
  Character: the fixed humanoid at the origin, facing +x (humanoid_common.xml
  / humanoid_body.xml, 85 hinges, 85 motors).
  Stand top 1.00 m at (0.30, -0.40); the floor is clear ahead for 5 m.
  DOF: 85 + 6 (ball); actuators: 85.
-->
<mujoco model="objik_demo_throw">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.002"/>
  <include file="../humanoid_common.xml"/>

  <custom>
    <numeric name="objik_stand_height" data="1.00"/>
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

    <!-- a stand (static): top 1.0 m high -->
    <body name="stand" pos="0.3 -0.4 0">
      <geom name="stand_foot" type="box" pos="0 0 0.01" size="0.15 0.15 0.01" material="wood"/>
      <geom name="stand_post" type="box" pos="0 0 0.5" size="0.025 0.025 0.48" material="wood"/>
      <geom name="stand_top" type="box" pos="0 0 0.99" size="0.07 0.07 0.01" material="wood" friction="0.6 0.005 0.0001"/>
    </body>

    <body name="ball" pos="0.30 -0.40 1.037">
      <include file="../objects/ball.xml"/>
    </body>
  </worldbody>
</mujoco>
