<!--
  ObjIK humanoid: shared top-level sections (defaults, contact exclusions,
  actuators, custom numerics, visual settings).

  <include file="humanoid_common.xml"/> at the top level of a scene, and
  <include file="humanoid_body.xml"/> inside <body name="pelvis"
  childclass="humanoid">. See humanoid.xml for the smallest complete scene.

  Actuators: one <motor> per joint (85), named exactly like its joint, gear 1,
  so ctrl is the joint torque in N m. Torque limits are generous human-scale
  values (trunk / hip 300, knee 250, ankle 150, neck / head 60, clavicle and
  shoulder 150, elbow 80, forearm twist and wrist 20, fingers 5 N m).
  Passive joint properties: damping and armature on every joint for stability
  at timestep 0.002 s (fingers: armature 0.002 kg m^2); the spine, neck, head
  and clavicles also have a passive stiffness toward the zero pose so the trunk
  stays upright with zero controls (it is an inverted pendulum on the fixed
  pelvis). Arms, hands and legs have no stiffness: with zero torque they hang.
-->
<mujoco>
  <visual>
    <global offwidth="1280" offheight="720"/>
    <quality shadowsize="4096"/>
  </visual>

  <!-- contact buffer for two hands full of fingers plus objects -->
  <size nconmax="400" njmax="1600"/>

  <custom>
    <!-- body height [m] (Winter proportions are fractions of it) -->
    <numeric name="objik_height" data="1.75"/>
    <!-- palm thickness [m]: the wrist target is moved this/2 along the back-of-hand axis (SPEC 4) -->
    <numeric name="objik_hand_thickness" data="0.03"/>
  </custom>

  <default>
    <default class="humanoid">
      <geom type="capsule" contype="1" conaffinity="1" condim="3" friction="1 0.005 0.0001" rgba="0.80 0.64 0.52 1"/>
      <joint type="hinge" damping="1" armature="0.01"/>
      <motor gear="1" ctrlrange="-100 100"/>
      <site type="sphere" size="0.005" group="4" rgba="0.1 0.4 0.9 0.5"/>
      <default class="trunk">
        <joint damping="20" armature="0.1" stiffness="300"/>
        <motor ctrlrange="-300 300"/>
      </default>
      <default class="neck">
        <joint damping="5" armature="0.02" stiffness="60"/>
        <motor ctrlrange="-60 60"/>
      </default>
      <default class="hip">
        <joint damping="10" armature="0.05"/>
        <motor ctrlrange="-300 300"/>
      </default>
      <default class="knee">
        <joint damping="5" armature="0.03"/>
        <motor ctrlrange="-250 250"/>
      </default>
      <default class="ankle">
        <joint damping="2" armature="0.01"/>
        <motor ctrlrange="-150 150"/>
      </default>
      <default class="clavicle">
        <joint damping="5" armature="0.02" stiffness="100"/>
        <motor ctrlrange="-150 150"/>
      </default>
      <default class="shoulder">
        <joint damping="2" armature="0.02"/>
        <motor ctrlrange="-150 150"/>
      </default>
      <default class="elbow">
        <joint damping="1" armature="0.01"/>
        <motor ctrlrange="-80 80"/>
      </default>
      <!-- forearm twist and wrist -->
      <default class="forearm">
        <joint damping="0.3" armature="0.005"/>
        <motor ctrlrange="-20 20"/>
      </default>
      <default class="finger">
        <joint damping="0.02" armature="0.002"/>
        <motor ctrlrange="-5 5"/>
        <geom friction="1.2 0.01 0.0002" rgba="0.82 0.66 0.55 1"/>
      </default>
      <default class="palm">
        <geom friction="1.2 0.01 0.0002" rgba="0.82 0.66 0.55 1"/>
      </default>
      <!-- anatomical landmarks (fingertips, palm centre, head top): hidden group 4 -->
      <default class="landmark">
        <site type="sphere" size="0.004" group="4" rgba="0.1 0.4 0.9 0.5"/>
      </default>
    </default>
  </default>

  <contact>
    <!-- Only neighbours that always touch. Parent/child pairs are filtered by MuJoCo already. -->
    <!-- the pelvis with its children: MuJoCo's parent/child filter does not apply when the pelvis
         is welded to the world (humanoid.xml), so these are listed explicitly -->
    <exclude body1="pelvis" body2="lumbar"/>
    <exclude body1="pelvis" body2="r_thigh"/>
    <exclude body1="pelvis" body2="l_thigh"/>
    <!-- spine segments two apart (their ellipsoids overlap when the spine bends) -->
    <exclude body1="pelvis" body2="thorax"/>
    <exclude body1="lumbar" body2="chest"/>
    <!-- forearm and hand meet at the wrist across the twist bone -->
    <exclude body1="r_forearm" body2="r_hand"/>
    <exclude body1="l_forearm" body2="l_hand"/>
    <!-- the thumb's proximal phalanx lies against the thenar side of the palm -->
    <exclude body1="r_hand" body2="r_thumb2"/>
    <exclude body1="l_hand" body2="l_thumb2"/>
  </contact>

  <actuator>
    <motor name="lumbar_x" joint="lumbar_x" class="trunk"/>
    <motor name="lumbar_y" joint="lumbar_y" class="trunk"/>
    <motor name="lumbar_z" joint="lumbar_z" class="trunk"/>
    <motor name="thorax_x" joint="thorax_x" class="trunk"/>
    <motor name="thorax_y" joint="thorax_y" class="trunk"/>
    <motor name="thorax_z" joint="thorax_z" class="trunk"/>
    <motor name="chest_x" joint="chest_x" class="trunk"/>
    <motor name="chest_y" joint="chest_y" class="trunk"/>
    <motor name="chest_z" joint="chest_z" class="trunk"/>
    <motor name="neck_x" joint="neck_x" class="neck"/>
    <motor name="neck_y" joint="neck_y" class="neck"/>
    <motor name="neck_z" joint="neck_z" class="neck"/>
    <motor name="head_x" joint="head_x" class="neck"/>
    <motor name="head_y" joint="head_y" class="neck"/>
    <motor name="head_z" joint="head_z" class="neck"/>
    <motor name="r_clavicle_elev" joint="r_clavicle_elev" class="clavicle"/>
    <motor name="r_clavicle_prot" joint="r_clavicle_prot" class="clavicle"/>
    <motor name="r_shoulder_flex" joint="r_shoulder_flex" class="shoulder"/>
    <motor name="r_shoulder_abd" joint="r_shoulder_abd" class="shoulder"/>
    <motor name="r_shoulder_rot" joint="r_shoulder_rot" class="shoulder"/>
    <motor name="r_elbow" joint="r_elbow" class="elbow"/>
    <motor name="r_forearm_twist" joint="r_forearm_twist" class="forearm"/>
    <motor name="r_wrist_flex" joint="r_wrist_flex" class="forearm"/>
    <motor name="r_wrist_dev" joint="r_wrist_dev" class="forearm"/>
    <motor name="r_thumb1_flex" joint="r_thumb1_flex" class="finger"/>
    <motor name="r_thumb1_abd" joint="r_thumb1_abd" class="finger"/>
    <motor name="r_thumb2_flex" joint="r_thumb2_flex" class="finger"/>
    <motor name="r_thumb3_flex" joint="r_thumb3_flex" class="finger"/>
    <motor name="r_index1_flex" joint="r_index1_flex" class="finger"/>
    <motor name="r_index1_abd" joint="r_index1_abd" class="finger"/>
    <motor name="r_index2_flex" joint="r_index2_flex" class="finger"/>
    <motor name="r_index3_flex" joint="r_index3_flex" class="finger"/>
    <motor name="r_middle1_flex" joint="r_middle1_flex" class="finger"/>
    <motor name="r_middle1_abd" joint="r_middle1_abd" class="finger"/>
    <motor name="r_middle2_flex" joint="r_middle2_flex" class="finger"/>
    <motor name="r_middle3_flex" joint="r_middle3_flex" class="finger"/>
    <motor name="r_ring1_flex" joint="r_ring1_flex" class="finger"/>
    <motor name="r_ring1_abd" joint="r_ring1_abd" class="finger"/>
    <motor name="r_ring2_flex" joint="r_ring2_flex" class="finger"/>
    <motor name="r_ring3_flex" joint="r_ring3_flex" class="finger"/>
    <motor name="r_little1_flex" joint="r_little1_flex" class="finger"/>
    <motor name="r_little1_abd" joint="r_little1_abd" class="finger"/>
    <motor name="r_little2_flex" joint="r_little2_flex" class="finger"/>
    <motor name="r_little3_flex" joint="r_little3_flex" class="finger"/>
    <motor name="l_clavicle_elev" joint="l_clavicle_elev" class="clavicle"/>
    <motor name="l_clavicle_prot" joint="l_clavicle_prot" class="clavicle"/>
    <motor name="l_shoulder_flex" joint="l_shoulder_flex" class="shoulder"/>
    <motor name="l_shoulder_abd" joint="l_shoulder_abd" class="shoulder"/>
    <motor name="l_shoulder_rot" joint="l_shoulder_rot" class="shoulder"/>
    <motor name="l_elbow" joint="l_elbow" class="elbow"/>
    <motor name="l_forearm_twist" joint="l_forearm_twist" class="forearm"/>
    <motor name="l_wrist_flex" joint="l_wrist_flex" class="forearm"/>
    <motor name="l_wrist_dev" joint="l_wrist_dev" class="forearm"/>
    <motor name="l_thumb1_flex" joint="l_thumb1_flex" class="finger"/>
    <motor name="l_thumb1_abd" joint="l_thumb1_abd" class="finger"/>
    <motor name="l_thumb2_flex" joint="l_thumb2_flex" class="finger"/>
    <motor name="l_thumb3_flex" joint="l_thumb3_flex" class="finger"/>
    <motor name="l_index1_flex" joint="l_index1_flex" class="finger"/>
    <motor name="l_index1_abd" joint="l_index1_abd" class="finger"/>
    <motor name="l_index2_flex" joint="l_index2_flex" class="finger"/>
    <motor name="l_index3_flex" joint="l_index3_flex" class="finger"/>
    <motor name="l_middle1_flex" joint="l_middle1_flex" class="finger"/>
    <motor name="l_middle1_abd" joint="l_middle1_abd" class="finger"/>
    <motor name="l_middle2_flex" joint="l_middle2_flex" class="finger"/>
    <motor name="l_middle3_flex" joint="l_middle3_flex" class="finger"/>
    <motor name="l_ring1_flex" joint="l_ring1_flex" class="finger"/>
    <motor name="l_ring1_abd" joint="l_ring1_abd" class="finger"/>
    <motor name="l_ring2_flex" joint="l_ring2_flex" class="finger"/>
    <motor name="l_ring3_flex" joint="l_ring3_flex" class="finger"/>
    <motor name="l_little1_flex" joint="l_little1_flex" class="finger"/>
    <motor name="l_little1_abd" joint="l_little1_abd" class="finger"/>
    <motor name="l_little2_flex" joint="l_little2_flex" class="finger"/>
    <motor name="l_little3_flex" joint="l_little3_flex" class="finger"/>
    <motor name="r_hip_flex" joint="r_hip_flex" class="hip"/>
    <motor name="r_hip_abd" joint="r_hip_abd" class="hip"/>
    <motor name="r_hip_rot" joint="r_hip_rot" class="hip"/>
    <motor name="r_knee" joint="r_knee" class="knee"/>
    <motor name="r_ankle_flex" joint="r_ankle_flex" class="ankle"/>
    <motor name="r_ankle_inv" joint="r_ankle_inv" class="ankle"/>
    <motor name="l_hip_flex" joint="l_hip_flex" class="hip"/>
    <motor name="l_hip_abd" joint="l_hip_abd" class="hip"/>
    <motor name="l_hip_rot" joint="l_hip_rot" class="hip"/>
    <motor name="l_knee" joint="l_knee" class="knee"/>
    <motor name="l_ankle_flex" joint="l_ankle_flex" class="ankle"/>
    <motor name="l_ankle_inv" joint="l_ankle_inv" class="ankle"/>
  </actuator>
</mujoco>
