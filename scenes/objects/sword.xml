<!--
  Object "sword": a short sword (free body), hilt 0.12 m, cross guard,
  blade 0.40 m, 0.9 kg.

  Insert inside the body that places it: <body name="sword" pos="hilt centre">.
  Frame: origin at the centre of the hilt, z along the sword toward the
  blade (pommel at -z).
  Grasp primitive: 0 grip_hilt  cylinder: the hilt, radius 0.016, half
  length 0.06, +z (the normal) toward the blade: with direction > 0 the
  thumb points toward the blade (SPEC §2, §4).
-->
<mujoco>
  <freejoint name="sword_free"/>
  <geom name="sword_hilt" type="cylinder" size="0.016 0.06" mass="0.15" friction="0.8 0.005 0.0001" rgba="0.35 0.2 0.1 1"/>
  <geom name="sword_pommel" type="sphere" pos="0 0 -0.07" size="0.022" mass="0.1" rgba="0.75 0.65 0.3 1"/>
  <geom name="sword_guard" type="box" pos="0 0 0.07" size="0.08 0.015 0.01" mass="0.15" rgba="0.75 0.65 0.3 1"/>
  <geom name="sword_blade" type="box" pos="0 0 0.28" size="0.022 0.003 0.20" mass="0.5" rgba="0.8 0.82 0.85 1"/>
  <site name="grip_hilt" type="cylinder" size="0.016 0.06" group="4" rgba="0.1 0.9 0.2 0.4"/>
</mujoco>
