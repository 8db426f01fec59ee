<!--
  Object "mug": a ceramic coffee mug with a handle (free body).

  Insert inside the body that places it, e.g.
    <body name="mug" pos="0.36 -0.28 0.9485" euler="0 0 -30">
      <include file="objects/mug.xml"/>
    </body>
  Frame: origin at the centre of the mug's cylinder, z up (the mug's axis);
  the handle is on the -y side. Resting height: origin 0.0485 m above the
  support (the thin base plate reaches 1 mm below the cylinder so the mug
  stands on a box-box contact, which gives four stable contact points).
  Size: radius 0.04 m, height 0.095 m. Mass 0.33 kg.
  Grasp primitives (CONTRACT.md), index order:
    0 grip_handle  cylinder: handle bar, radius 0.006, half length 0.028, +z along the bar
    1 grip_body    cylinder: the mug itself, radius 0.04, half length 0.0475, +z = mug axis
-->
<mujoco>
  <freejoint name="mug_free"/>
  <geom name="mug_cup" type="cylinder" size="0.04 0.0475" mass="0.28" friction="0.6 0.005 0.0001" rgba="0.92 0.92 0.88 1"/>
  <geom name="mug_base" type="box" pos="0 0 -0.047" size="0.027 0.027 0.0015" mass="0.01" friction="0.6 0.005 0.0001" rgba="0.92 0.92 0.88 1"/>
  <!-- handle: a vertical bar joined to the wall by two horizontal arms -->
  <geom name="mug_handle" type="capsule" fromto="0 -0.068 -0.028 0 -0.068 0.028" size="0.006" mass="0.02" friction="0.6 0.005 0.0001" rgba="0.92 0.92 0.88 1"/>
  <geom name="mug_handle_top" type="capsule" fromto="0 -0.036 0.028 0 -0.068 0.028" size="0.006" mass="0.01" friction="0.6 0.005 0.0001" rgba="0.92 0.92 0.88 1"/>
  <geom name="mug_handle_bottom" type="capsule" fromto="0 -0.036 -0.028 0 -0.068 -0.028" size="0.006" mass="0.01" friction="0.6 0.005 0.0001" rgba="0.92 0.92 0.88 1"/>
  <site name="grip_handle" type="cylinder" pos="0 -0.068 0" size="0.006 0.028" group="4" rgba="0.1 0.9 0.2 0.4"/>
  <site name="grip_body" type="cylinder" pos="0 0 0" size="0.04 0.0475" group="4" rgba="0.1 0.9 0.2 0.25"/>
</mujoco>
