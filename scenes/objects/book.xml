<!--
  Object "book": a hardcover book lying flat (free body), 0.24 x 0.17 x 0.03 m, 0.6 kg.

  Insert inside the body that places it: <body name="book" pos="x y support+0.015">.
  Frame: origin at the centre; the long edge (0.24) along x, the short edge
  (0.17) along y, the thickness (0.03) along z.
  Grasp primitive: 0 grip_book  box with the book's half extents 0.12 0.085 0.015
  (shortest edge 0.03 <= 1.5 x hand length: a one-hand box grip, SPEC 4).
-->
<mujoco>
  <freejoint name="book_free"/>
  <geom name="book" type="box" size="0.12 0.085 0.015" mass="0.6" friction="0.6 0.005 0.0001" rgba="0.15 0.3 0.6 1"/>
  <site name="grip_book" type="box" size="0.12 0.085 0.015" group="4" rgba="0.1 0.9 0.2 0.3"/>
</mujoco>
