<!--
  Object "teapot": a teapot with a side handle and a spout (free body),
  body 0.16 m wide, 0.12 m high, 0.9 kg (filled: it must not tilt).

  Insert inside the body that places it: <body name="teapot" pos="x y support+0.061">.
  Frame: origin at the centre of the pot, z up (the pot's axis); the handle
  is on the -y side, the spout on the +y side. Resting height: origin 0.061
  m above the support (a thin box base under the pot, as objects/mug.xml).
  Grasp primitives (CONTRACT.md), index order:
    0 grip_handle  cylinder: the vertical handle bar, radius 0.008, half length 0.035, +z up
    1 grip_lid     sphere: the lid knob, radius 0.012, normal +z
-->
<mujoco>
  <freejoint name="teapot_free"/>
  <geom name="teapot_pot" type="ellipsoid" size="0.08 0.08 0.06" mass="0.8" friction="0.6 0.005 0.0001" rgba="0.75 0.2 0.15 1"/>
  <geom name="teapot_base" type="box" pos="0 0 -0.058" size="0.045 0.045 0.003" mass="0.03" friction="0.6 0.005 0.0001" rgba="0.75 0.2 0.15 1"/>
  <geom name="teapot_knob" type="sphere" pos="0 0 0.066" size="0.012" mass="0.01" rgba="0.75 0.2 0.15 1"/>
  <geom name="teapot_spout" type="capsule" fromto="0 0.07 0.0 0 0.13 0.05" size="0.01" mass="0.02" rgba="0.75 0.2 0.15 1"/>
  <geom name="teapot_handle" type="capsule" fromto="0 -0.115 -0.035 0 -0.115 0.035" size="0.008" mass="0.02" friction="0.6 0.005 0.0001" rgba="0.75 0.2 0.15 1"/>
  <geom name="teapot_handle_top" type="capsule" fromto="0 -0.07 0.035 0 -0.115 0.035" size="0.008" mass="0.01" rgba="0.75 0.2 0.15 1"/>
  <geom name="teapot_handle_bottom" type="capsule" fromto="0 -0.07 -0.035 0 -0.115 -0.035" size="0.008" mass="0.01" rgba="0.75 0.2 0.15 1"/>
  <site name="grip_handle" type="cylinder" pos="0 -0.115 0" size="0.008 0.035" group="4" rgba="0.1 0.9 0.2 0.4"/>
  <site name="grip_lid" type="sphere" pos="0 0 0.066" size="0.012" group="4" rgba="0.1 0.9 0.2 0.4"/>
</mujoco>
