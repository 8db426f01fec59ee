<!--
  A humanoid built differently from scenes/humanoid.xml, to check that the
  reach experiment works on a rig the project's own code was not tuned to
  (issue 5 "What must be shown"; `objik run reach --scene` on this file).

  Differences from the project's humanoid:
  - it faces world +y (its right is world +x), not +x;
  - its rest pose (qpos0) is a T-pose, arms straight out sideways, palms
    down, not arms hanging;
  - shoulders and wrists are ball joints (MuJoCo `ball`, a cone limit each),
    not three and two hinges; there is no forearm twist bone (the wrist ball
    takes the twist);
  - rigid clavicles, a two-segment spine without joints, legs without joints;
  - hands with three fingers (thumb, index, one merged "rest" finger: SPEC
    5 applies the pose's thumb, index and middle to them), two or three
    knuckles each;
  - other names (humerus / radius / carpus ...) and other proportions: a
    1.55 m tall character (upper arm 0.28 m, forearm 0.24 m, hand 0.17 m);
  - no actuators (dynamic mode drives it by applied joint forces).
  Its body frames are written in the character's own frame (x forward,
  y left, z up) inside the root `hips`, which the scene turns by 90 degrees.
  Objects: the ball, the mug and the book of scenes/objects on a shelf
  within reach of the right hand.
-->
<mujoco model="objik_ball_joint_humanoid">
  <compiler angle="degree" autolimits="true"/>
  <option timestep="0.002"/>

  <default>
    <default class="rig">
      <geom type="capsule" size="0.03" rgba="0.55 0.6 0.75 1" density="1000"/>
      <joint damping="2" armature="0.01"/>
      <default class="finger">
        <!-- fingers and palm touch objects, not each other -->
        <geom size="0.008" rgba="0.6 0.65 0.8 1" contype="2" conaffinity="1"/>
        <joint damping="0.05" armature="0.001" range="0 90"/>
      </default>
    </default>
  </default>

  <asset>
    <texture name="grid" type="2d" builtin="checker" width="512" height="512" rgb1="0.32 0.36 0.40" rgb2="0.26 0.29 0.33"/>
    <material name="grid" texture="grid" texrepeat="8 8" reflectance="0.05"/>
  </asset>

  <worldbody>
    <light name="key" pos="1.5 -1.0 3.0" dir="-0.5 0.3 -1" directional="true" diffuse="0.7 0.7 0.7"/>
    <geom name="floor" type="plane" size="5 5 0.1" material="grid"/>

    <!-- the character: root welded to the world, facing +y -->
    <body name="hips" pos="0 0 0.82" euler="0 0 90" childclass="rig">
      <geom name="hips" type="capsule" fromto="0 -0.08 0 0 0.08 0" size="0.07"/>
      <body name="thigh_R" pos="0 -0.08 -0.04">
        <geom fromto="0 0 0 0 0 -0.38" size="0.05"/>
        <body name="shin_R" pos="0 0 -0.38">
          <geom fromto="0 0 0 0 0 -0.36" size="0.04"/>
        </body>
      </body>
      <body name="thigh_L" pos="0 0.08 -0.04">
        <geom fromto="0 0 0 0 0 -0.38" size="0.05"/>
        <body name="shin_L" pos="0 0 -0.38">
          <geom fromto="0 0 0 0 0 -0.36" size="0.04"/>
        </body>
      </body>
      <body name="belly" pos="0 0 0.1">
        <geom fromto="0 0 0 0 0 0.16" size="0.09"/>
        <body name="ribcage" pos="0 0 0.2">
          <geom fromto="0 -0.04 0.08 0 0.04 0.08" size="0.085"/>
          <body name="neck" pos="0 0 0.2">
            <geom fromto="0 0 0 0 0 0.06" size="0.03"/>
            <body name="skull" pos="0 0 0.1">
              <geom type="sphere" size="0.09"/>
            </body>
          </body>

          <!-- right arm: along -y at rest, palm down (palm = -z) -->
          <body name="collar_R" pos="0 -0.03 0.18">
            <geom fromto="0 0 0 0 -0.12 0" size="0.02"/>
            <body name="humerus_R" pos="0 -0.13 0">
              <joint name="shoulder_R" type="ball" range="0 150"/>
              <geom fromto="0 0 0 0 -0.26 0" size="0.032"/>
              <body name="radius_R" pos="0 -0.28 0">
                <!-- + = flexion: the forearm turns forward (about +z) -->
                <joint name="elbow_R" axis="0 0 1" range="0 145"/>
                <geom fromto="0 0 0 0 -0.22 0" size="0.026"/>
                <body name="carpus_R" pos="0 -0.24 0">
                  <joint name="wrist_R" type="ball" range="0 150"/>
                  <geom type="box" pos="0 -0.045 0" size="0.035 0.045 0.012" contype="2" conaffinity="1"/>
                  <body name="thumb1_R" pos="0.03 -0.02 -0.005" euler="0 0 -30">
                    <joint name="thumb1_R" class="finger" axis="0 0 -1" range="-20 60"/>
                    <geom class="finger" fromto="0 0 0 0 -0.04 0"/>
                    <body name="thumb2_R" pos="0 -0.04 0">
                      <joint name="thumb2_R" class="finger" axis="1 0 0"/>
                      <geom class="finger" fromto="0 0 0 0 -0.03 0"/>
                    </body>
                  </body>
                  <body name="index1_R" pos="0.02 -0.09 0">
                    <joint name="index1_R" class="finger" axis="1 0 0"/>
                    <geom class="finger" fromto="0 0 0 0 -0.038 0"/>
                    <body name="index2_R" pos="0 -0.038 0">
                      <joint name="index2_R" class="finger" axis="1 0 0"/>
                      <geom class="finger" fromto="0 0 0 0 -0.024 0"/>
                      <body name="index3_R" pos="0 -0.024 0">
                        <joint name="index3_R" class="finger" axis="1 0 0"/>
                        <geom class="finger" fromto="0 0 0 0 -0.02 0"/>
                      </body>
                    </body>
                  </body>
                  <body name="rest1_R" pos="-0.015 -0.09 0">
                    <joint name="rest1_R" class="finger" axis="1 0 0"/>
                    <geom class="finger" fromto="0 0 0 0 -0.04 0" size="0.014"/>
                    <body name="rest2_R" pos="0 -0.04 0">
                      <joint name="rest2_R" class="finger" axis="1 0 0"/>
                      <geom class="finger" fromto="0 0 0 0 -0.026 0" size="0.013"/>
                      <body name="rest3_R" pos="0 -0.026 0">
                        <joint name="rest3_R" class="finger" axis="1 0 0"/>
                        <geom class="finger" fromto="0 0 0 0 -0.02 0" size="0.012"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>

          <!-- left arm: the mirror image (along +y, axes mirrored) -->
          <body name="collar_L" pos="0 0.03 0.18">
            <geom fromto="0 0 0 0 0.12 0" size="0.02"/>
            <body name="humerus_L" pos="0 0.13 0">
              <joint name="shoulder_L" type="ball" range="0 150"/>
              <geom fromto="0 0 0 0 0.26 0" size="0.032"/>
              <body name="radius_L" pos="0 0.28 0">
                <joint name="elbow_L" axis="0 0 -1" range="0 145"/>
                <geom fromto="0 0 0 0 0.22 0" size="0.026"/>
                <body name="carpus_L" pos="0 0.24 0">
                  <joint name="wrist_L" type="ball" range="0 150"/>
                  <geom type="box" pos="0 0.045 0" size="0.035 0.045 0.012" contype="2" conaffinity="1"/>
                  <body name="thumb1_L" pos="0.03 0.02 -0.005" euler="0 0 30">
                    <joint name="thumb1_L" class="finger" axis="0 0 1" range="-20 60"/>
                    <geom class="finger" fromto="0 0 0 0 0.04 0"/>
                    <body name="thumb2_L" pos="0 0.04 0">
                      <joint name="thumb2_L" class="finger" axis="-1 0 0"/>
                      <geom class="finger" fromto="0 0 0 0 0.03 0"/>
                    </body>
                  </body>
                  <body name="index1_L" pos="0.02 0.09 0">
                    <joint name="index1_L" class="finger" axis="-1 0 0"/>
                    <geom class="finger" fromto="0 0 0 0 0.038 0"/>
                    <body name="index2_L" pos="0 0.038 0">
                      <joint name="index2_L" class="finger" axis="-1 0 0"/>
                      <geom class="finger" fromto="0 0 0 0 0.024 0"/>
                      <body name="index3_L" pos="0 0.024 0">
                        <joint name="index3_L" class="finger" axis="-1 0 0"/>
                        <geom class="finger" fromto="0 0 0 0 0.02 0"/>
                      </body>
                    </body>
                  </body>
                  <body name="rest1_L" pos="-0.015 0.09 0">
                    <joint name="rest1_L" class="finger" axis="-1 0 0"/>
                    <geom class="finger" fromto="0 0 0 0 0.04 0" size="0.014"/>
                    <body name="rest2_L" pos="0 0.04 0">
                      <joint name="rest2_L" class="finger" axis="-1 0 0"/>
                      <geom class="finger" fromto="0 0 0 0 0.026 0" size="0.013"/>
                      <body name="rest3_L" pos="0 0.026 0">
                        <joint name="rest3_L" class="finger" axis="-1 0 0"/>
                        <geom class="finger" fromto="0 0 0 0 0.02 0" size="0.012"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>

    <!-- a shelf (top 0.93 m high) and the objects on it, in front of the
         right shoulder (world (0.16, 0, 1.30)) -->
    <body name="shelf" pos="0.22 0.38 0">
      <geom name="shelf" type="box" pos="0 0 0.455" size="0.22 0.16 0.475" rgba="0.55 0.38 0.22 1"/>
    </body>
    <body name="ball" pos="0.38 0.44 0.967">
      <include file="../objects/ball.xml"/>
    </body>
    <body name="mug" pos="0.28 0.3 0.9785" euler="0 0 60">
      <include file="../objects/mug.xml"/>
    </body>
    <body name="book" pos="0.1 0.44 0.945" euler="0 0 90">
      <include file="../objects/book.xml"/>
    </body>
  </worldbody>
</mujoco>
