<!--
  ObjIK catching scene (issue 6): the humanoid (pelvis fixed) facing +x and
  four objects to throw at it, parked on a side table behind it to the left.

  Character: humanoid_body.xml / humanoid_common.xml (85 hinge DOF, 85
  motors), at the origin, facing +x, left = +y; shoulders at (0, -/+0.20,
  1.4315). Reach envelope: a sphere of radius objik_reach_radius around each
  shoulder (upper arm 0.3255 + forearm 0.2555 + ~0.09 to the palm point).
  Thrown objects (free bodies, objects/*.xml, centre of mass at the body
  origin): ball (grip_ball), bottle (grip_bottle, grip_neck), book
  (grip_book), card (the keycard, grip_edge_card; here also
  grip_edge_card_far, _right and _left on its other three edges: a card in
  flight may be pinched at any edge, not only the one that overhangs the
  book in table.xml). The thrower
  (sim/include/objik/sim/throws.h) teleports one to its release point 2-5 m
  in front (+x) by writing its free joint's qpos/qvel; between throws every
  object is parked back on the side table (its pose in this file = qpos0).
  The side table is 2.5 m behind and 3 m to the left, out of the flights' way.
  Air drag: off here (opt.density = opt.viscosity = 0); SetAirDrag() switches
  MuJoCo's fluid forces on at run time.
  DOF: 85 (humanoid) + 4 x 6 (objects) = 109; actuators: 85.
-->
<mujoco model="objik_catch">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.002"/>
  <include file="humanoid_common.xml"/>

  <custom>
    <!-- radius of each arm's reach sphere around its shoulder [m] -->
    <numeric name="objik_reach_radius" data="0.67"/>
    <!-- side table top height [m] -->
    <numeric name="objik_side_table_height" data="0.80"/>
    <!-- natural frequency of the dynamic drive's tracking [Hz] (the
         default is 6): a catch asks the arm to match a flying object's
         speed within 50-100 ms. Pooled over seeds 1-3 x 120 throws the
         dynamic catcher held 73 / 80 / 81 / 86 / 85 / 86 of 252 catchable
         throws at 4 / 6 / 10 / 15 / 20 / 25 Hz, with noise 68 at 6 and
         76 at 15; the motors' torque limits are the same. -->
    <numeric name="objik_drive_hz" data="15"/>
  </custom>

  <statistic center="1.5 0 1.2" extent="4"/>

  <asset>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512" rgb1="0.32 0.36 0.40" rgb2="0.26 0.29 0.33"/>
    <material name="grid" texture="grid" texrepeat="16 16" reflectance="0.05"/>
    <material name="wood" rgba="0.55 0.38 0.22 1"/>
  </asset>

  <worldbody>
    <light name="key" pos="2.0 -1.5 4.0" dir="-0.4 0.3 -1" directional="true" diffuse="0.7 0.7 0.7"/>
    <geom name="floor" type="plane" size="8 8 0.1" material="grid"/>
    <camera name="overview" pos="3.0 -4.5 2.6" xyaxes="0.83 0.56 0 -0.2 0.3 0.93"/>
    <camera name="side" pos="1.8 -5.0 1.4" xyaxes="1 0 0 0 0.05 1"/>
    <camera name="thrower" pos="5.5 0 1.6" xyaxes="0 1 0 -0.12 0 1"/>

    <body name="pelvis" pos="0 0 0.96" childclass="humanoid">
      <include file="humanoid_body.xml"/>
    </body>

    <!-- the side table: static (no joint), top at z = 0.80 -->
    <body name="side_table" pos="-2.5 3.0 0">
      <geom name="side_table_top" type="box" pos="0 0 0.78" size="0.30 0.40 0.02" material="wood" friction="0.5 0.005 0.0001"/>
      <geom name="side_table_leg_a" type="box" pos="-0.26 -0.36 0.38" size="0.025 0.025 0.38" material="wood"/>
      <geom name="side_table_leg_b" type="box" pos="-0.26 0.36 0.38" size="0.025 0.025 0.38" material="wood"/>
      <geom name="side_table_leg_c" type="box" pos="0.26 -0.36 0.38" size="0.025 0.025 0.38" material="wood"/>
      <geom name="side_table_leg_d" type="box" pos="0.26 0.36 0.38" size="0.025 0.025 0.38" material="wood"/>
    </body>

    <!-- parked objects on the side table (z = 0.80); each pos puts it at rest -->
    <body name="ball" pos="-2.5 2.75 0.837">
      <include file="objects/ball.xml"/>
    </body>
    <body name="bottle" pos="-2.5 2.92 0.90">
      <include file="objects/bottle.xml"/>
    </body>
    <body name="book" pos="-2.5 3.15 0.815">
      <include file="objects/book.xml"/>
    </body>
    <body name="card" pos="-2.5 3.15 0.8304">
      <include file="objects/card.xml"/>
      <!-- the other three edges (as grip_edge_card: site x along the edge,
           size[0] its half length, site +y into the card) -->
      <site name="grip_edge_card_far" type="box" pos="0 0.027 0" quat="0 0 0 1" size="0.0428 0.002 0.0008" group="4" rgba="0.1 0.9 0.2 0.5"/>
      <site name="grip_edge_card_right" type="box" pos="0.0428 0 0" quat="0.7071068 0 0 0.7071068" size="0.027 0.002 0.0008" group="4" rgba="0.1 0.9 0.2 0.5"/>
      <site name="grip_edge_card_left" type="box" pos="-0.0428 0 0" quat="0.7071068 0 0 -0.7071068" size="0.027 0.002 0.0008" group="4" rgba="0.1 0.9 0.2 0.5"/>
    </body>
  </worldbody>
</mujoco>
