<!--
  Object "parcel": a flat cardboard parcel (free body), 0.32 x 0.24 x 0.08 m, 1.0 kg.

  Insert inside the body that places it: <body name="parcel" pos="x y support+0.04">.
  Frame: origin at the centre; the long edge (0.32) along x, the short edge
  (0.24) along y, the height (0.08) along z.
  Grasp primitive: 0 grip_parcel  box with the parcel's half extents 0.16 0.12 0.04
  (shortest edge 0.08 <= 1.5 x hand length: a one-hand box grip, SPEC 4).
-->
<mujoco>
  <freejoint name="parcel_free"/>
  <geom name="parcel" type="box" size="0.16 0.12 0.04" mass="1.0" friction="0.7 0.005 0.0001" rgba="0.7 0.55 0.35 1"/>
  <site name="grip_parcel" type="box" size="0.16 0.12 0.04" group="4" rgba="0.1 0.9 0.2 0.3"/>
</mujoco>
