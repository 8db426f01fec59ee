<!--
  Demo scenario "sword_draw" (issue 4 §4): cylinder primitive with a
  direction (SPEC §2: direction > 0 puts the thumb along the primitive's
  normal, here toward the blade). The sword stands blade up in a rack at
  the character's front right, its pommel in the rack's cup; the right
  hand grabs the hilt with the thumb toward the blade and HOLDs it while
  the sword is drawn out of the rack, 0.20 m up and 0.06 m forward.
  Script: sword_draw.script.
  Character: the fixed humanoid at the origin, facing +x (humanoid_common.xml
  / humanoid_body.xml, 85 hinges, 85 motors).
  The sword (objects/sword.xml, upright: +z toward the blade is world up)
  has its hilt centre at (0.30, -0.40, 1.20), the pommel in the cup (top
  1.105 m high).
  DOF: 85 + 6 (sword); actuators: 85.
-->
<mujoco model="objik_demo_sword_draw">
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

    <!-- the rack (static): a post behind the sword, a cup under the pommel -->
    <body name="rack" pos="0.30 -0.40 0">
      <geom name="rack_foot" type="box" pos="0.06 0 0.01" size="0.12 0.12 0.01" material="wood"/>
      <geom name="rack_post" type="box" pos="0.10 0 0.72" size="0.015 0.015 0.71" material="wood"/>
      <geom name="rack_cup_arm" type="box" pos="0.06 0 1.095" size="0.04 0.01 0.005" material="wood"/>
      <geom name="rack_cup" type="cylinder" pos="0 0 1.10" size="0.026 0.005" material="wood"/>
    </body>

    <body name="sword" pos="0.30 -0.40 1.20">
      <include file="../objects/sword.xml"/>
    </body>
  </worldbody>
</mujoco>
