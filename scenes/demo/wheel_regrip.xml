<!--
  Demo scenario "wheel_regrip" (issue 4 §4, SPEC §2 primitiveIndex): the
  right hand grabs a steering wheel's rim on the right, 65 deg from 12
  o'clock (primitive 0), and HOLDs it while the wheel turns 60 deg
  clockwise (the hand follows it down); the host then ends that HOLD and
  starts a GRAB on the next primitive (1), which the turn brought to where
  the first grip began, and HOLDs it while the wheel turns another 60 deg.
  The wheel is held at 0 from the start (a steering wheel does not spin
  freely: the reaching hand would knock it a few degrees).
  Script: wheel_regrip.script.
  Character: the fixed humanoid at the origin, facing +x (humanoid_common.xml
  / humanoid_body.xml, 85 hinges, 85 motors).
  The wheel (objects/wheel.xml, rim radius 0.17 m) stands upright facing
  the character (euler 0 -90 0: its axis toward -x, 12 o'clock up), hub at
  (0.38, -0.12, 1.10), on a static column.
  DOF: 85 + 1 (wheel hinge); actuators: 85.
-->
<mujoco model="objik_demo_wheel_regrip">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.002"/>
  <include file="../humanoid_common.xml"/>

  <statistic center="0.3 -0.1 1.0" extent="1.4"/>

  <asset>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512" rgb1="0.32 0.36 0.40" rgb2="0.26 0.29 0.33"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.05"/>
    <material name="metal" rgba="0.45 0.45 0.48 1"/>
  </asset>

  <worldbody>
    <light name="key" pos="1.5 -1.0 3.0" dir="-0.5 0.3 -1" directional="true" diffuse="0.7 0.7 0.7"/>
    <geom name="floor" type="plane" size="5 5 0.1" material="grid"/>
    <camera name="overview" pos="1.9 -1.6 1.9" xyaxes="0.645 0.764 0 -0.34 0.287 0.895"/>

    <body name="pelvis" pos="0 0 0.96" childclass="humanoid">
      <include file="../humanoid_body.xml"/>
    </body>

    <!-- the column (static) carrying the wheel's hub -->
    <body name="column" pos="0.38 -0.12 0">
      <geom name="column_foot" type="box" pos="0.12 0 0.01" size="0.12 0.12 0.01" material="metal"/>
      <geom name="column_post" type="capsule" fromto="0.12 0 0.02 0.12 0 1.10" size="0.025" material="metal"/>
      <geom name="column_arm" type="capsule" fromto="0.12 0 1.10 0.03 0 1.10" size="0.025" material="metal"/>
      <body name="wheel" pos="0 0 1.10" euler="0 -90 0">
        <include file="../objects/wheel.xml"/>
      </body>
    </body>
  </worldbody>
</mujoco>
