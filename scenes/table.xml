<!--
  ObjIK default scene: the humanoid (pelvis fixed) at a standing-height table
  with six objects (CONTRACT.md "Scenes").

  Character: humanoid_body.xml / humanoid_common.xml (85 hinge DOF, 85 motors,
  one per joint with the joint's name), standing at the origin, facing +x,
  its left is +y; right shoulder at (0, -0.20, 1.4315).
  Table: top surface 1.00 m high (a standing work counter: the pelvis is
  fixed, so the trunk cannot lean; at 0.75 m the objects are out of reach,
  at 0.90 m the forearm points so steeply down that a handle needs ~25-45°
  of wrist flexion and radial deviation; at 1.00 m the analytic IK keeps
  the wrist inside its anatomical range), near edge 0.25 m in front of the pelvis, 0.60 m deep
  (x 0.25 .. 0.85), 1.20 m wide (y -0.60 .. 0.60).
  Objects (objects/*.xml, one file each): five free bodies and one fixed
  panel, all within ~0.6 m of the right shoulder (the crate also of the left):
    mug    (0.36, -0.28)  handle toward the front right      grip_handle, grip_body
    ball   (0.30, -0.45)                                     grip_ball
    book   (0.385, -0.07) long edge along x                  grip_book
    card   on the book, overhanging its right edge by 15 mm  grip_edge_card
    crate  (0.42, 0.28)   two-hand box (0.45 m along y)      grip_crate
    panel  (0.60, -0.15)  fixed, button 1.30 m high          grip_button_panel
  DOF: 85 (humanoid) + 5 x 6 (free objects) = 115; actuators: 85.
-->
<mujoco model="objik_table">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.002"/>
  <include file="humanoid_common.xml"/>

  <custom>
    <!-- table top height [m] and the x of its near edge [m] -->
    <numeric name="objik_table_height" data="1.00"/>
    <numeric name="objik_table_near_edge" data="0.25"/>
  </custom>

  <statistic center="0.3 0 1.0" extent="1.6"/>

  <asset>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512" rgb1="0.32 0.36 0.40" rgb2="0.26 0.29 0.33"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.05"/>
    <material name="wood" rgba="0.55 0.38 0.22 1"/>
  </asset>

  <worldbody>
    <light name="key" pos="1.5 -1.0 3.0" dir="-0.5 0.3 -1" directional="true" diffuse="0.7 0.7 0.7"/>
    <geom name="floor" type="plane" size="5 5 0.1" material="grid"/>
    <camera name="overview" pos="2.2 -1.9 2.2" xyaxes="0.698 0.716 0 -0.305 0.297 0.905"/>
    <camera name="side" pos="0.35 -2.2 1.2" xyaxes="1 0 0 0 0.1 1"/>

    <body name="pelvis" pos="0 0 0.96" childclass="humanoid">
      <include file="humanoid_body.xml"/>
    </body>

    <!-- the table: static (no joint) -->
    <body name="table" pos="0.55 0 0">
      <geom name="table_top" type="box" pos="0 0 0.98" size="0.30 0.60 0.02" material="wood" friction="0.5 0.005 0.0001"/>
      <geom name="table_leg_fr" type="box" pos="-0.26 -0.56 0.48" size="0.025 0.025 0.48" material="wood"/>
      <geom name="table_leg_fl" type="box" pos="-0.26 0.56 0.48" size="0.025 0.025 0.48" material="wood"/>
      <geom name="table_leg_br" type="box" pos="0.26 -0.56 0.48" size="0.025 0.025 0.48" material="wood"/>
      <geom name="table_leg_bl" type="box" pos="0.26 0.56 0.48" size="0.025 0.025 0.48" material="wood"/>
    </body>

    <!-- objects on the table top (z = 1.00); each body's pos puts it at rest -->
    <body name="mug" pos="0.36 -0.28 1.048" euler="0 0 -30">
      <include file="objects/mug.xml"/>
    </body>
    <body name="ball" pos="0.30 -0.45 1.037">
      <include file="objects/ball.xml"/>
    </body>
    <body name="book" pos="0.385 -0.07 1.015">
      <include file="objects/book.xml"/>
    </body>
    <body name="card" pos="0.38 -0.143 1.03">
      <include file="objects/card.xml"/>
    </body>
    <body name="crate" pos="0.42 0.28 1.15">
      <include file="objects/crate.xml"/>
    </body>
    <body name="panel" pos="0.60 -0.15 1">
      <include file="objects/panel.xml"/>
    </body>
  </worldbody>
</mujoco>
