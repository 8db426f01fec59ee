<!--
  Demo scenario "book_handover" (issue 4 §4): two characters. The first
  (pelvis, at the origin, facing +x) picks the book up from a stand and
  carries it in front of it (CARRY under the carry clip); the second
  (b_pelvis, facing it) grabs the carried book with its right hand, then
  carries it as is (CARRY_AS_IS: the most recent CARRY places the object,
  SPEC §2), and the first lets go.
  Script: book_handover.script.
  Characters: the fixed humanoid at the origin, facing +x
  (humanoid_common.xml / humanoid_body.xml), and its copy with every name
  prefixed "b_" (humanoid_b_common.xml / humanoid_b_body.xml, written by
  tools/prefix_humanoid.py) at (0.78, -0.45), turned 180 deg about z
  (facing -x; its right shoulder at y = -0.25). 2 x 85 hinges, 2 x 85
  motors.
  The book lies on a narrow stand (top 1.00 m) as in book_pickup.xml.
  DOF: 170 + 6 (book); actuators: 170.
-->
<mujoco model="objik_demo_book_handover">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.002"/>
  <include file="../humanoid_common.xml"/>
  <include file="humanoid_b_common.xml"/>

  <custom>
    <numeric name="objik_stand_height" data="1.00"/>
  </custom>

  <statistic center="0.4 -0.2 1.0" extent="1.6"/>

  <asset>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512" rgb1="0.32 0.36 0.40" rgb2="0.26 0.29 0.33"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.05"/>
    <material name="wood" rgba="0.55 0.38 0.22 1"/>
  </asset>

  <worldbody>
    <light name="key" pos="1.5 -1.0 3.0" dir="-0.5 0.3 -1" directional="true" diffuse="0.7 0.7 0.7"/>
    <geom name="floor" type="plane" size="5 5 0.1" material="grid"/>
    <camera name="overview" pos="0.4 -2.2 1.7" xyaxes="1 0 0 0 0.4 0.917"/>

    <body name="pelvis" pos="0 0 0.96" childclass="humanoid">
      <include file="../humanoid_body.xml"/>
    </body>

    <body name="b_pelvis" pos="0.78 -0.45 0.96" euler="0 0 180" childclass="humanoid">
      <include file="humanoid_b_body.xml"/>
    </body>

    <!-- a narrow stand (static) -->
    <body name="stand" pos="0.36 -0.34 0">
      <geom name="stand_foot" type="box" pos="0 0 0.01" size="0.15 0.15 0.01" material="wood"/>
      <geom name="stand_post" type="box" pos="0 0 0.50" size="0.03 0.03 0.49" material="wood"/>
      <geom name="stand_top" type="box" pos="0 0 0.99" size="0.04 0.10 0.01" material="wood" friction="0.6 0.005 0.0001"/>
    </body>

    <body name="book" pos="0.36 -0.34 1.015" euler="0 0 90">
      <include file="../objects/book.xml"/>
    </body>
  </worldbody>
</mujoco>
