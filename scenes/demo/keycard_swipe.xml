<!--
  Demo scenario "keycard_swipe" (issue 4 §4): edge primitive (SPEC §4 rule
  4): the right hand pinches a key card by its top edge where it stands in
  the slot of a card reader on the table, and HOLDs it while the card is
  swiped forward through the slot: the hand follows the card.
  Script: keycard_swipe.script.
  Character: the fixed humanoid at the origin, facing +x (humanoid_common.xml
  / humanoid_body.xml, 85 hinges, 85 motors).
  Table top 0.90 m, near edge x = 0.25. The reader (static) is a block
  0.26 m long (along x) on the table with a 6 mm slot along x at y = -0.30,
  its top 1.04 m high. The card (objects/card.xml) stands upright in the
  slot (euler -90 0 0: its gripped long edge on top, along x, its inside
  down), centre (0.33, -0.30, 1.05): 17 mm of it inside the slot.
  DOF: 85 + 6 (card); actuators: 85.
-->
<mujoco model="objik_demo_keycard_swipe">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.002"/>
  <include file="../humanoid_common.xml"/>

  <custom>
    <numeric name="objik_table_height" data="0.90"/>
  </custom>

  <statistic center="0.3 -0.1 1.0" extent="1.4"/>

  <asset>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512" rgb1="0.32 0.36 0.40" rgb2="0.26 0.29 0.33"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.05"/>
    <material name="wood" rgba="0.55 0.38 0.22 1"/>
    <material name="reader" rgba="0.2 0.2 0.22 1"/>
  </asset>

  <worldbody>
    <light name="key" pos="1.5 -1.0 3.0" dir="-0.5 0.3 -1" directional="true" diffuse="0.7 0.7 0.7"/>
    <geom name="floor" type="plane" size="5 5 0.1" material="grid"/>
    <camera name="overview" pos="1.9 -1.6 1.9" xyaxes="0.645 0.764 0 -0.34 0.287 0.895"/>

    <body name="pelvis" pos="0 0 0.96" childclass="humanoid">
      <include file="../humanoid_body.xml"/>
    </body>

    <!-- the table (static): top 0.90 m, near edge x = 0.25 -->
    <body name="table" pos="0.55 0 0">
      <geom name="table_top" type="box" pos="0 0 0.88" size="0.30 0.60 0.02" material="wood" friction="0.5 0.005 0.0001"/>
      <geom name="table_leg_fr" type="box" pos="-0.26 -0.56 0.43" size="0.025 0.025 0.43" material="wood"/>
      <geom name="table_leg_fl" type="box" pos="-0.26 0.56 0.43" size="0.025 0.025 0.43" material="wood"/>
      <geom name="table_leg_br" type="box" pos="0.26 -0.56 0.43" size="0.025 0.025 0.43" material="wood"/>
      <geom name="table_leg_bl" type="box" pos="0.26 0.56 0.43" size="0.025 0.025 0.43" material="wood"/>
    </body>

    <!-- the card reader (static): two jaws either side of a 6 mm slot along x -->
    <body name="reader" pos="0.40 -0.30 0.90">
      <geom name="reader_base" type="box" pos="0 0 0.01" size="0.13 0.03 0.01" material="reader"/>
      <geom name="reader_jaw_r" type="box" pos="0 -0.016 0.08" size="0.13 0.013 0.06" material="reader"/>
      <geom name="reader_jaw_l" type="box" pos="0 0.016 0.08" size="0.13 0.013 0.06" material="reader"/>
    </body>

    <body name="card" pos="0.33 -0.30 1.05" euler="-90 0 0">
      <include file="../objects/card.xml"/>
    </body>
  </worldbody>
</mujoco>
