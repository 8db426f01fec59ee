<!--
  ObjIK humanoid, with a FREE root joint ("root") on the pelvis.

  A 1.75 m, 70 kg adult standing at the origin, facing +x (its left is +y),
  zero pose = anatomical neutral. 85 hinge DOF, 85 motors (one per joint, same
  name). The pelvis carries <freejoint name="root"/>, starting at standing height
  (pelvis origin 0.96 m, shoulders 1.4315 m). With zero controls it falls
  over (nothing balances it); humanoid.xml is the same character with the
  pelvis welded to the world. DOF: 6 (root) + 85. Body tree: humanoid_body.xml; defaults,
  actuators, exclusions and custom numerics: humanoid_common.xml.
-->
<mujoco model="objik_humanoid_free">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.002"/>
  <include file="humanoid_common.xml"/>

  <asset>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512" rgb1="0.32 0.36 0.40" rgb2="0.26 0.29 0.33"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.05"/>
  </asset>

  <worldbody>
    <light name="key" pos="1.5 -1.0 3.0" dir="-0.5 0.3 -1" directional="true" diffuse="0.7 0.7 0.7"/>
    <geom name="floor" type="plane" size="5 5 0.1" material="grid"/>
    <camera name="front" pos="2.6 -0.6 1.3" xyaxes="0.23 0.97 0 -0.1 0.02 0.99"/>
    <body name="pelvis" pos="0 0 0.96" childclass="humanoid">
      <freejoint name="root"/>
      <include file="humanoid_body.xml"/>
    </body>
  </worldbody>
</mujoco>
