<!--
  Object "bottle": a 0.33 l glass bottle (free body), 0.22 m tall, 0.36 kg.

  Insert inside the body that places it: <body name="bottle" pos="x y support+0.1">.
  Frame: origin at the centre of mass, z along the bottle's axis (neck up).
  The masses are placed so the centre of mass is exactly at the origin
  (0.02 x -0.097 + 0.3 x -0.009 + 0.04 x 0.116 = 0): a free flight of the
  origin is then ballistic (the thrower requires it). Resting height: origin
  0.10 m above the support; the thin base plate reaches 1 mm below the body
  cylinder so the bottle stands on a box-box contact (four contact points).
  Geoms: body cylinder r 0.035, z -0.099 .. 0.081 (0.3 kg); neck cylinder
  r 0.013, z 0.081 .. 0.151 (0.04 kg); base plate (0.02 kg).
  Grasp primitives (CONTRACT.md), index order:
    0 grip_bottle  cylinder: the body, radius 0.035, half length 0.09, +z = axis
    1 grip_neck    cylinder: the neck, radius 0.013, half length 0.035, +z = axis
-->
<mujoco>
  <freejoint name="bottle_free"/>
  <geom name="bottle_body" type="cylinder" pos="0 0 -0.009" size="0.035 0.09" mass="0.3" friction="0.6 0.005 0.0001" rgba="0.2 0.55 0.3 0.85"/>
  <geom name="bottle_neck" type="cylinder" pos="0 0 0.116" size="0.013 0.035" mass="0.04" friction="0.6 0.005 0.0001" rgba="0.2 0.55 0.3 0.85"/>
  <geom name="bottle_base" type="box" pos="0 0 -0.097" size="0.024 0.024 0.003" mass="0.02" friction="0.6 0.005 0.0001" rgba="0.2 0.55 0.3 0.85"/>
  <site name="grip_bottle" type="cylinder" pos="0 0 -0.009" size="0.035 0.09" group="4" rgba="0.1 0.9 0.2 0.25"/>
  <site name="grip_neck" type="cylinder" pos="0 0 0.116" size="0.013 0.035" group="4" rgba="0.1 0.9 0.2 0.4"/>
</mujoco>
