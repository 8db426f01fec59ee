<!--
  Object "wheel": a steering wheel on a hinge (jointed, not free), rim
  radius 0.17 m (tube 14 mm), three spokes.

  Insert inside the (fixed) body that places its hub: <body name="wheel" pos="hub" euler="...">.
  Frame: origin at the hub, z = the steering axis (toward the driver), the
  rim in the x-y plane, x = 12 o'clock, y = 9 o'clock as the driver sees
  it. The hinge "wheel_hinge" turns about z: + = counter-clockwise as the
  driver sees it, -540 .. 540 deg, with damping.
  Grasp primitives (CONTRACT.md): six cylinders on the rim, every 60 deg,
  each along the rim's tangent (radius 0.014, half length 0.04); index i
  sits at -65 + 60 i deg about z from 12 o'clock (0: a little above 3
  o'clock on the driver's right, 1: just right of 12 o'clock, ...), so a
  right hand that turned the wheel 60 deg clockwise from primitive i finds
  primitive i + 1 where i was (the thesis's re-grip, SPEC §2).
-->
<mujoco>
  <joint name="wheel_hinge" type="hinge" axis="0 0 1" range="-540 540" damping="0.5" armature="0.02"/>
  <geom name="wheel_hub" type="cylinder" size="0.03 0.02" mass="0.3" rgba="0.15 0.15 0.17 1"/>
  <geom name="wheel_rim0" type="capsule" fromto="0.1700 0.0000 0 0.1472 0.0850 0" size="0.014" mass="0.05" friction="0.9 0.005 0.0001" rgba="0.15 0.15 0.17 1"/>
  <geom name="wheel_rim1" type="capsule" fromto="0.1472 0.0850 0 0.0850 0.1472 0" size="0.014" mass="0.05" friction="0.9 0.005 0.0001" rgba="0.15 0.15 0.17 1"/>
  <geom name="wheel_rim2" type="capsule" fromto="0.0850 0.1472 0 0.0000 0.1700 0" size="0.014" mass="0.05" friction="0.9 0.005 0.0001" rgba="0.15 0.15 0.17 1"/>
  <geom name="wheel_rim3" type="capsule" fromto="0.0000 0.1700 0 -0.0850 0.1472 0" size="0.014" mass="0.05" friction="0.9 0.005 0.0001" rgba="0.15 0.15 0.17 1"/>
  <geom name="wheel_rim4" type="capsule" fromto="-0.0850 0.1472 0 -0.1472 0.0850 0" size="0.014" mass="0.05" friction="0.9 0.005 0.0001" rgba="0.15 0.15 0.17 1"/>
  <geom name="wheel_rim5" type="capsule" fromto="-0.1472 0.0850 0 -0.1700 0.0000 0" size="0.014" mass="0.05" friction="0.9 0.005 0.0001" rgba="0.15 0.15 0.17 1"/>
  <geom name="wheel_rim6" type="capsule" fromto="-0.1700 0.0000 0 -0.1472 -0.0850 0" size="0.014" mass="0.05" friction="0.9 0.005 0.0001" rgba="0.15 0.15 0.17 1"/>
  <geom name="wheel_rim7" type="capsule" fromto="-0.1472 -0.0850 0 -0.0850 -0.1472 0" size="0.014" mass="0.05" friction="0.9 0.005 0.0001" rgba="0.15 0.15 0.17 1"/>
  <geom name="wheel_rim8" type="capsule" fromto="-0.0850 -0.1472 0 -0.0000 -0.1700 0" size="0.014" mass="0.05" friction="0.9 0.005 0.0001" rgba="0.15 0.15 0.17 1"/>
  <geom name="wheel_rim9" type="capsule" fromto="-0.0000 -0.1700 0 0.0850 -0.1472 0" size="0.014" mass="0.05" friction="0.9 0.005 0.0001" rgba="0.15 0.15 0.17 1"/>
  <geom name="wheel_rim10" type="capsule" fromto="0.0850 -0.1472 0 0.1472 -0.0850 0" size="0.014" mass="0.05" friction="0.9 0.005 0.0001" rgba="0.15 0.15 0.17 1"/>
  <geom name="wheel_rim11" type="capsule" fromto="0.1472 -0.0850 0 0.1700 -0.0000 0" size="0.014" mass="0.05" friction="0.9 0.005 0.0001" rgba="0.15 0.15 0.17 1"/>
  <geom name="wheel_spoke0" type="capsule" fromto="0 0 0 0.0000 0.1600 0" size="0.01" mass="0.05" rgba="0.3 0.3 0.32 1"/>
  <geom name="wheel_spoke1" type="capsule" fromto="0 0 0 -0.1386 -0.0800 0" size="0.01" mass="0.05" rgba="0.3 0.3 0.32 1"/>
  <geom name="wheel_spoke2" type="capsule" fromto="0 0 0 0.1386 -0.0800 0" size="0.01" mass="0.05" rgba="0.3 0.3 0.32 1"/>
  <site name="grip_rim0" type="cylinder" pos="0.0718 -0.1541 0" zaxis="0.9063 0.4226 0" size="0.014 0.04" group="4" rgba="0.1 0.9 0.2 0.4"/>
  <site name="grip_rim1" type="cylinder" pos="0.1694 -0.0148 0" zaxis="0.0872 0.9962 0" size="0.014 0.04" group="4" rgba="0.1 0.9 0.2 0.4"/>
  <site name="grip_rim2" type="cylinder" pos="0.0975 0.1393 0" zaxis="-0.8192 0.5736 0" size="0.014 0.04" group="4" rgba="0.1 0.9 0.2 0.4"/>
  <site name="grip_rim3" type="cylinder" pos="-0.0718 0.1541 0" zaxis="-0.9063 -0.4226 0" size="0.014 0.04" group="4" rgba="0.1 0.9 0.2 0.4"/>
  <site name="grip_rim4" type="cylinder" pos="-0.1694 0.0148 0" zaxis="-0.0872 -0.9962 0" size="0.014 0.04" group="4" rgba="0.1 0.9 0.2 0.4"/>
  <site name="grip_rim5" type="cylinder" pos="-0.0975 -0.1393 0" zaxis="0.8192 -0.5736 0" size="0.014 0.04" group="4" rgba="0.1 0.9 0.2 0.4"/>
</mujoco>
