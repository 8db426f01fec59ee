<!--
  Demo scenario "lever_pull" (issue 4 §4): the right hand grabs the lever's
  ball knob (sphere primitive with its normal, direction 1: the normal
  leaves through the back of the hand) and HOLDs it while the lever turns
  on its hinge toward the character and back: the hand follows the knob.
  Script: lever_pull.script.
  Character: the fixed humanoid at the origin, facing +x (humanoid_common.xml
  / humanoid_body.xml, 85 hinges, 85 motors).
  The lever (objects/lever.xml) stands on a fixed pedestal: pivot at
  (0.50, -0.25, 0.80), knob 0.40 m above it (1.20 m high) at angle 0.
  DOF: 85 + 1 (lever hinge); actuators: 85.
-->
<mujoco model="objik_demo_lever_pull">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.002"/>
  <include file="../humanoid_common.xml"/>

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

    <!-- the pedestal (static) carrying the lever's pivot -->
    <body name="pedestal" pos="0.50 -0.25 0">
      <geom name="pedestal" type="box" pos="0 0 0.39" size="0.08 0.08 0.39" material="wood"/>
      <body name="lever" pos="0 0 0.80">
        <include file="../objects/lever.xml"/>
      </body>
    </body>
  </worldbody>
</mujoco>
