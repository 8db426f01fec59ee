<!--
  Object "lever": a floor-standing lever with a ball knob, on a hinge
  (jointed, not free): the arm is 0.40 m long, the knob a 0.03 m ball.

  Insert inside the (fixed) body that places its pivot: <body name="lever" pos="pivot">.
  Frame: origin at the pivot, z along the arm (upright at angle 0); the
  hinge "lever_hinge" turns about y: a positive angle tips the knob toward
  +x (away from a character facing +x), -60 .. 60 deg, with damping.
  Grasp primitive: 0 grip_knob  sphere: radius 0.03 at the arm's top,
  normal +z (along the arm: with direction != 0 it leaves through the back
  of the hand, so the hand sits on top of the knob).
-->
<mujoco>
  <joint name="lever_hinge" type="hinge" axis="0 1 0" range="-60 60" damping="2" armature="0.05"/>
  <geom name="lever_arm" type="capsule" fromto="0 0 0 0 0 0.37" size="0.012" mass="0.3" rgba="0.6 0.6 0.62 1"/>
  <geom name="lever_knob" type="sphere" pos="0 0 0.40" size="0.03" mass="0.1" rgba="0.1 0.1 0.1 1"/>
  <site name="grip_knob" type="sphere" pos="0 0 0.40" size="0.03" group="4" rgba="0.1 0.9 0.2 0.4"/>
</mujoco>
