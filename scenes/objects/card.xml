<!--
  Object "card": a credit / key card (ISO/IEC 7810 ID-1: 85.6 x 54 mm; 0.8 mm thick here), 5 g (free body).

  Insert inside the body that places it: <body name="card" pos="x y support+0.0004">.
  In table.xml it lies on the book with its -y long edge overhanging the
  book by 15 mm, so fingers can close on that edge.
  Frame: origin at the centre; long edges along x, short edges along y.
  Grasp primitive: 0 grip_edge_card  edge primitive (CONTRACT.md): the site
  sits on the middle of the -y long edge, site x runs along the edge with
  size[0] = half the edge length (0.0428), and site +y points into the card.
-->
<mujoco>
  <freejoint name="card_free"/>
  <geom name="card" type="box" size="0.0428 0.027 0.0004" mass="0.005" friction="0.7 0.005 0.0001" rgba="0.85 0.7 0.15 1"/>
  <site name="grip_edge_card" type="box" pos="0 -0.027 0" size="0.0428 0.002 0.0008" group="4" rgba="0.1 0.9 0.2 0.5"/>
</mujoco>
