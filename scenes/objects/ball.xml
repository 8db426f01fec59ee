<!--
  Object "ball": a baseball-sized ball (free body), radius 0.037 m, 0.145 kg.

  Insert inside the body that places it: <body name="ball" pos="x y support+0.037">.
  Frame: origin at the centre. condim 6 with a small rolling friction so it
  stays where it is put on a level table (and still rolls if pushed).
  Grasp primitive: 0 grip_ball  sphere, radius 0.037, normal = +z (up).
-->
<mujoco>
  <freejoint name="ball_free"/>
  <geom name="ball" type="sphere" size="0.037" mass="0.145" condim="6" friction="0.8 0.005 0.001" rgba="0.85 0.25 0.15 1"/>
  <site name="grip_ball" type="sphere" size="0.037" group="4" rgba="0.1 0.9 0.2 0.3"/>
</mujoco>
