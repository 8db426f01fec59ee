<!--
  Object "panel": a fixed control panel standing on the table with one push button.

  No joint: the body is welded to whatever it is inserted in (the world in
  table.xml), so it never moves. Insert as <body name="panel" pos="x y support">.
  Frame: origin at the centre of the base plate's underside, z up; the
  upright plate faces -x (toward a character standing at the origin).
  Button: red disc, radius 15 mm, centre 0.30 m above the base, sticking out
  10 mm from the plate; its geom is "panel_button" (contact with it = pressed).
  Grasp primitive: 0 grip_button_panel  button: origin on the button surface,
  site +z = -x (out of the button, toward the finger).
-->
<mujoco>
  <geom name="panel_base" type="box" pos="0 0 0.01" size="0.06 0.12 0.01" friction="0.6 0.005 0.0001" rgba="0.3 0.3 0.32 1"/>
  <geom name="panel_plate" type="box" pos="0 0 0.19" size="0.015 0.12 0.17" friction="0.6 0.005 0.0001" rgba="0.35 0.35 0.38 1"/>
  <geom name="panel_button" type="cylinder" pos="-0.02 0 0.30" euler="0 90 0" size="0.015 0.005" friction="0.6 0.005 0.0001" rgba="0.85 0.1 0.1 1"/>
  <site name="grip_button_panel" type="cylinder" pos="-0.025 0 0.30" euler="0 -90 0" size="0.015 0.001" group="4" rgba="0.1 0.9 0.2 0.5"/>
</mujoco>
