<!--
  Object "crate": an open plastic crate (free body), outer size 0.32 (x) x 0.45 (y) x 0.30 (z) m,
  walls 12 mm, 2.0 kg.

  Insert inside the body that places it: <body name="crate" pos="x y support+0.15">.
  Frame: origin at the centre of the outer box; the open side is +z.
  Its shortest edge (0.30 m) is longer than the hand span 1.5 x 0.189 = 0.2835 m,
  so the box primitive asks for two flat hands on opposite faces (SPEC 4);
  the face pair closest to the body x axis is the +-y pair (0.45 m apart).
  Grasp primitive: 0 grip_crate  box with the outer half extents 0.16 0.225 0.15.
-->
<mujoco>
  <freejoint name="crate_free"/>
  <geom name="crate_bottom" type="box" pos="0 0 -0.144" size="0.16 0.225 0.006" mass="0.5" friction="0.5 0.005 0.0001" rgba="0.2 0.55 0.3 1"/>
  <geom name="crate_wall_front" type="box" pos="-0.154 0 0.006" size="0.006 0.225 0.144" mass="0.35" friction="0.5 0.005 0.0001" rgba="0.2 0.55 0.3 1"/>
  <geom name="crate_wall_back" type="box" pos="0.154 0 0.006" size="0.006 0.225 0.144" mass="0.35" friction="0.5 0.005 0.0001" rgba="0.2 0.55 0.3 1"/>
  <geom name="crate_wall_right" type="box" pos="0 -0.219 0.006" size="0.148 0.006 0.144" mass="0.4" friction="0.5 0.005 0.0001" rgba="0.2 0.55 0.3 1"/>
  <geom name="crate_wall_left" type="box" pos="0 0.219 0.006" size="0.148 0.006 0.144" mass="0.4" friction="0.5 0.005 0.0001" rgba="0.2 0.55 0.3 1"/>
  <site name="grip_crate" type="box" size="0.16 0.225 0.15" group="4" rgba="0.1 0.9 0.2 0.15"/>
</mujoco>
