<!--
  Demo scenario "book_pickup" (issue 4 §4): one-hand box grip (SPEC §4 box,
  shortest edge 0.03 m <= hand span): the right hand grabs the book lying
  on the table, then CARRY with the carry clip lifts it.
  Script: book_pickup.script. Character: the fixed humanoid at the origin,
  facing +x (humanoid_common.xml / humanoid_body.xml, 85 hinges, 85 motors).
  The book lies on a narrow stand (top 1.00 m, 0.08 x 0.20 m) 0.36 m ahead,
  0.34 m to the right (14 cm outside the shoulder: there the SPEC §4 grip is
  within the wrist's range; 0.28 m to the right it asks for more extension
  and radial deviation than the wrist has and the palm ends 8 mm off its
  contact), its long edge across (along y), overhanging the stand
  by 4.5 cm in front and behind so the fingers can close around the near
  long edge; the hand comes from the front, palm on the near face.
  DOF: 85 + 6 (book); actuators: 85.
-->
<mujoco model="objik_demo_book_pickup">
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
