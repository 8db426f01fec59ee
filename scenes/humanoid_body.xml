<!--
  ObjIK humanoid: the body tree (pelvis geometry and everything below it).

  This file is <include>d INSIDE <body name="pelvis" childclass="humanoid"> by
  humanoid.xml (pelvis welded to the world), humanoid_free.xml (free joint) and
  every scene; it is not a model on its own. Defaults, contact exclusions,
  actuators and custom numerics are in humanoid_common.xml (included at the top
  level). See scenes/README.md for the conventions.

  Frame: world z up, the character faces +x, its left is +y. Every body frame is
  parallel to the world frame in the zero pose (qpos0 = anatomical neutral:
  standing, arms hanging, palms facing the thighs, fingers extended).
  DOF: 85 hinges (spine 9, neck + head 6, legs 2 x 6, arms 2 x 29: clavicle 2,
  shoulder 3, elbow 1, forearm twist 1, wrist 2, thumb 4, four fingers x 4).
  Sign convention: a positive angle is the anatomical motion named in the
  joint comment (flexion, abduction, internal rotation, pronation, ulnar
  deviation ...). Left-side axes mirror the right-side ones, so the sign means
  the same motion on both sides.

  Proportions: body height H = 1.75 m, Winter (2009), "Biomechanics and Motor
  Control of Human Movement", table 4.1: upper arm 0.186 H = 0.3255 m, forearm
  0.146 H = 0.2555 m, hand 0.108 H = 0.189 m (wrist -> middle fingertip, palm
  0.100 m), shoulder height 0.818 H = 1.4315 m, hip 0.530 H, knee 0.285 H,
  ankle 0.039 H, foot 0.152 H; shoulder joints 0.40 m apart. Finger phalanx
  ratios after Buryanov & Kotiuk (2010).
  Masses: total 70 kg, Winter / Dempster segment fractions: hand 0.6 %,
  forearm 1.6 % (elbow part 0.70 kg + twist part 0.42 kg), upper arm 2.8 %,
  thigh 10 %, shank 4.65 %, foot 1.45 %, head + neck 8.1 %, trunk 49.7 %
  (pelvis 14.2 %, abdomen, thorax incl. clavicles). Geom masses are set
  explicitly; inertias follow from the geom shapes.
  Joint ranges: AAOS (Greene & Heckman 1994, "The Clinical Measurement of Joint
  Motion"), Soucie et al. 2011 (Haemophilia 17:500) normative values, Kapandji
  "The Physiology of the Joints", cited next to each group.
-->
<mujoco>
  <!-- pelvis (root). Origin 0.96 m above the floor; the hip joints are 0.03 m below it, 0.17 m apart. -->
  <geom name="pelvis" type="ellipsoid" pos="-0.01 0 0" size="0.10 0.145 0.09" mass="9.94"/>
  <!-- spine: three 3-DOF segments. Joint names are <body>_<axis>; + = right-handed rotation about the world-aligned axis:
       _x + = bend to the right, _y + = flexion (bend forward), _z + = turn to the left.
       Ranges: AAOS thoracolumbar (flexion 80, extension 25, lateral bending 35, rotation 45) split over the three segments. -->
  <body name="lumbar" pos="0 0 0.08">
    <joint name="lumbar_x" class="trunk" axis="1 0 0" range="-15 15"/>
    <joint name="lumbar_y" class="trunk" axis="0 1 0" range="-15 45"/>
    <joint name="lumbar_z" class="trunk" axis="0 0 1" range="-10 10"/>
    <geom name="lumbar" type="ellipsoid" pos="0 0 0.04" size="0.095 0.13 0.08" mass="5.0"/>
    <body name="thorax" pos="0 0 0.12">
      <joint name="thorax_x" class="trunk" axis="1 0 0" range="-12 12"/>
      <joint name="thorax_y" class="trunk" axis="0 1 0" range="-10 25"/>
      <joint name="thorax_z" class="trunk" axis="0 0 1" range="-15 15"/>
      <geom name="thorax" type="ellipsoid" pos="0 0 0.05" size="0.10 0.135 0.09" mass="7.0"/>
      <!-- chest: carries the neck and both clavicles (the "arms bone" of SPEC 3). -->
      <body name="chest" pos="0 0 0.12">
        <joint name="chest_x" class="trunk" axis="1 0 0" range="-8 8"/>
        <joint name="chest_y" class="trunk" axis="0 1 0" range="-5 15"/>
        <joint name="chest_z" class="trunk" axis="0 0 1" range="-20 20"/>
        <geom name="chest" type="ellipsoid" pos="0 0 0.06" size="0.105 0.14 0.12" mass="12.05"/>
        <!-- neck and head. Ranges: AAOS cervical spine (flexion 45, extension 45, lateral bending 45, rotation 60), split neck / head. -->
        <body name="neck" pos="0 0 0.18">
          <joint name="neck_x" class="neck" axis="1 0 0" range="-30 30"/>
          <joint name="neck_y" class="neck" axis="0 1 0" range="-30 30"/>
          <joint name="neck_z" class="neck" axis="0 0 1" range="-45 45"/>
          <geom name="neck" type="capsule" fromto="0 0 0.02 0 0 0.09" size="0.048" mass="1.0"/>
          <body name="head" pos="0 0 0.11">
            <joint name="head_x" class="neck" axis="1 0 0" range="-15 15"/>
            <joint name="head_y" class="neck" axis="0 1 0" range="-15 15"/>
            <joint name="head_z" class="neck" axis="0 0 1" range="-15 15"/>
            <geom name="head" type="sphere" pos="0.015 0 0.085" size="0.095" mass="4.67"/>
            <site name="head_top" class="landmark" pos="0 0 0.18"/>
          </body>
        </body>
        <!-- ===== right arm ===== -->
        <!-- clavicle: origin at the sternoclavicular joint. Ranges: Ludewig et al. 2009 / Kapandji (elevation ~30, depression ~10, pro/retraction ~20). -->
        <body name="r_clavicle" pos="0.04 -0.035 0.135">
          <joint name="r_clavicle_elev" class="clavicle" axis="-1 0 0" range="-10 30"/>  <!-- + = elevation (shoulder up) -->
          <joint name="r_clavicle_prot" class="clavicle" axis="0 0 1" range="-20 20"/>  <!-- + = protraction (shoulder forward) -->
          <geom type="capsule" fromto="0 0 0 -0.04 -0.165 0.0165" size="0.012" mass="0.2"/>
          <geom name="r_shoulder" type="sphere" pos="-0.04 -0.165 0.0165" size="0.045" mass="0.2"/>
          <!-- upper arm: origin at the glenohumeral joint. Order: flexion, then abduction about the flexed x axis, then rotation about the arm. -->
          <!-- Ranges: AAOS / Soucie et al. 2011 (flexion 180, extension 60, abduction 180, adduction 30, rotation 90 / 90). -->
          <body name="r_upper_arm" pos="-0.04 -0.165 0.0165">
            <joint name="r_shoulder_flex" class="shoulder" axis="0 -1 0" range="-60 180"/>  <!-- + = flexion (arm forward/up), - = extension -->
            <joint name="r_shoulder_abd" class="shoulder" axis="-1 0 0" range="-30 180"/>  <!-- + = abduction (arm out sideways), - = adduction -->
            <joint name="r_shoulder_rot" class="shoulder" axis="0 0 1" range="-90 90"/>  <!-- + = internal (medial) rotation, - = external -->
            <geom type="capsule" fromto="0 0 -0.05 0 0 -0.29" size="0.04" mass="1.96"/>
            <!-- forearm: origin at the elbow. AAOS elbow flexion 0-150. -->
            <body name="r_forearm" pos="0 0 -0.3255">
              <joint name="r_elbow" class="elbow" axis="0 -1 0" range="0 150"/>  <!-- + = flexion -->
              <geom type="capsule" fromto="0 0 -0.01 0 0 -0.13" size="0.033" mass="0.7"/>
              <!-- forearm twist bone (in series): origin AT THE WRIST; pronation/supination about the forearm axis. AAOS / Soucie 2011: ~80-90 each way. Carries the distal half of the forearm. -->
              <body name="r_forearm_twist" pos="0 0 -0.2555">
                <joint name="r_forearm_twist" class="forearm" axis="0 0 1" range="-85 85"/>  <!-- + = pronation (palm turns backward), - = supination -->
                <geom type="capsule" fromto="0 0 0.125 0 0 0.02" size="0.026" mass="0.42"/>
                <!-- hand: origin at the wrist (same point as the twist bone). Palm faces +y on the right hand (the thigh), thumb forward (+x). -->
                <!-- Ranges: AAOS (flexion 80, extension 70, radial deviation 20, ulnar deviation 30; Soucie 2011 ~35 ulnar). -->
                <body name="r_hand" pos="0 0 0">
                  <joint name="r_wrist_flex" class="forearm" axis="1 0 0" range="-70 80"/>  <!-- + = flexion (toward the palm), - = extension -->
                  <joint name="r_wrist_dev" class="forearm" axis="0 1 0" range="-20 35"/>  <!-- + = ulnar deviation (toward the little finger), - = radial -->
                  <geom name="r_palm" class="palm" type="box" pos="-0.0075 0 -0.05" size="0.041 0.015 0.05" mass="0.30"/>
                  <site name="r_palm_center" class="landmark" pos="-0.0075 0.015 -0.07"/>
                  <!-- thumb: CMC (2 DOF), MCP, IP. Rest direction 0.22 0.22 -0.95 (down, toward the palm side and radially).
                       Ranges: AAOS (CMC palmar abduction 0-70, extension 20, MCP 0-50, IP 0-80), Kapandji for CMC flexion. -->
                  <body name="r_thumb1" childclass="finger" pos="0.026 0.01 -0.024">
                    <joint name="r_thumb1_flex" class="finger" axis="0.1892 0.9461 0.2629" range="-20 50"/>  <!-- + = CMC flexion (across the palm toward the little finger) -->
                    <joint name="r_thumb1_abd" class="finger" axis="0.9648 -0.193 0.1787" range="-15 60"/>  <!-- + = CMC palmar abduction (away from the palm); zero is slightly abducted -->
                    <geom type="capsule" fromto="0.0018 0.0018 -0.0076 0.0101 0.0101 -0.0437" size="0.0115" mass="0.015"/>
                    <body name="r_thumb2" pos="0.0101 0.0101 -0.0437">
                      <joint name="r_thumb2_flex" class="finger" axis="0.5708 0.761 0.3084" range="-10 55"/>  <!-- + = MCP flexion -->
                      <geom type="capsule" fromto="0 0 0 0.007 0.007 -0.0304" size="0.01" mass="0.009"/>
                      <body name="r_thumb3" pos="0.007 0.007 -0.0304">
                        <joint name="r_thumb3_flex" class="finger" axis="0.5708 0.761 0.3084" range="-15 80"/>  <!-- + = IP flexion -->
                        <geom type="capsule" fromto="0 0 0 0.004 0.004 -0.0171" size="0.009" mass="0.006"/>
                        <site name="r_thumb_tip" class="landmark" pos="0.0059 0.0059 -0.0257"/>
                      </body>
                    </body>
                  </body>
                  <!-- fingers: MCP flexion + abduction, PIP, DIP. Ranges: AAOS / Hume et al. 1990 (MCP 0-90, hyperextension ~20, PIP 0-110, DIP 0-80). -->
                  <body name="r_index1" childclass="finger" pos="0.021 0 -0.097">
                    <joint name="r_index1_flex" class="finger" axis="1 0 0" range="-20 90"/>  <!-- + = MCP flexion -->
                    <joint name="r_index1_abd" class="finger" axis="0 -1 0" range="-10 20"/>  <!-- + = MCP abduction (spread away from the middle finger) -->
                    <geom type="capsule" fromto="0 0 0 0 0 -0.042" size="0.009" mass="0.013"/>
                    <body name="r_index2" pos="0 0 -0.042">
                      <joint name="r_index2_flex" class="finger" axis="1 0 0" range="0 110"/>  <!-- + = PIP flexion -->
                      <geom type="capsule" fromto="0 0 0 0 0 -0.025" size="0.008" mass="0.007"/>
                      <body name="r_index3" pos="0 0 -0.025">
                        <joint name="r_index3_flex" class="finger" axis="1 0 0" range="0 80"/>  <!-- + = DIP flexion -->
                        <geom type="capsule" fromto="0 0 -0.002 0 0 -0.0128" size="0.0072" mass="0.005"/>
                        <site name="r_index_tip" class="landmark" pos="0 0 -0.02"/>
                      </body>
                    </body>
                  </body>
                  <body name="r_middle1" childclass="finger" pos="0 0 -0.1">
                    <joint name="r_middle1_flex" class="finger" axis="1 0 0" range="-20 90"/>  <!-- + = MCP flexion -->
                    <joint name="r_middle1_abd" class="finger" axis="0 -1 0" range="-10 20"/>  <!-- + = MCP radial deviation -->
                    <geom type="capsule" fromto="0 0 0 0 0 -0.044" size="0.009" mass="0.014"/>
                    <body name="r_middle2" pos="0 0 -0.044">
                      <joint name="r_middle2_flex" class="finger" axis="1 0 0" range="0 110"/>  <!-- + = PIP flexion -->
                      <geom type="capsule" fromto="0 0 0 0 0 -0.026" size="0.0082" mass="0.008"/>
                      <body name="r_middle3" pos="0 0 -0.026">
                        <joint name="r_middle3_flex" class="finger" axis="1 0 0" range="0 80"/>  <!-- + = DIP flexion -->
                        <geom type="capsule" fromto="0 0 -0.002 0 0 -0.0116" size="0.0074" mass="0.005"/>
                        <site name="r_middle_tip" class="landmark" pos="0 0 -0.019"/>
                      </body>
                    </body>
                  </body>
                  <body name="r_ring1" childclass="finger" pos="-0.02 0 -0.097">
                    <joint name="r_ring1_flex" class="finger" axis="1 0 0" range="-20 90"/>  <!-- + = MCP flexion -->
                    <joint name="r_ring1_abd" class="finger" axis="0 1 0" range="-10 20"/>  <!-- + = MCP abduction (spread away from the middle finger) -->
                    <geom type="capsule" fromto="0 0 0 0 0 -0.041" size="0.0088" mass="0.012"/>
                    <body name="r_ring2" pos="0 0 -0.041">
                      <joint name="r_ring2_flex" class="finger" axis="1 0 0" range="0 110"/>  <!-- + = PIP flexion -->
                      <geom type="capsule" fromto="0 0 0 0 0 -0.025" size="0.0078" mass="0.007"/>
                      <body name="r_ring3" pos="0 0 -0.025">
                        <joint name="r_ring3_flex" class="finger" axis="1 0 0" range="0 80"/>  <!-- + = DIP flexion -->
                        <geom type="capsule" fromto="0 0 -0.002 0 0 -0.012" size="0.007" mass="0.004"/>
                        <site name="r_ring_tip" class="landmark" pos="0 0 -0.019"/>
                      </body>
                    </body>
                  </body>
                  <body name="r_little1" childclass="finger" pos="-0.039 0 -0.09">
                    <joint name="r_little1_flex" class="finger" axis="1 0 0" range="-20 90"/>  <!-- + = MCP flexion -->
                    <joint name="r_little1_abd" class="finger" axis="0 1 0" range="-10 20"/>  <!-- + = MCP abduction (spread away from the middle finger) -->
                    <geom type="capsule" fromto="0 0 0 0 0 -0.033" size="0.0078" mass="0.008"/>
                    <body name="r_little2" pos="0 0 -0.033">
                      <joint name="r_little2_flex" class="finger" axis="1 0 0" range="0 110"/>  <!-- + = PIP flexion -->
                      <geom type="capsule" fromto="0 0 0 0 0 -0.019" size="0.007" mass="0.004"/>
                      <body name="r_little3" pos="0 0 -0.019">
                        <joint name="r_little3_flex" class="finger" axis="1 0 0" range="0 80"/>  <!-- + = DIP flexion -->
                        <geom type="capsule" fromto="0 0 -0.002 0 0 -0.0106" size="0.0064" mass="0.003"/>
                        <site name="r_little_tip" class="landmark" pos="0 0 -0.017"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
        <!-- ===== left arm ===== -->
        <!-- clavicle: origin at the sternoclavicular joint. Ranges: Ludewig et al. 2009 / Kapandji (elevation ~30, depression ~10, pro/retraction ~20). -->
        <body name="l_clavicle" pos="0.04 0.035 0.135">
          <joint name="l_clavicle_elev" class="clavicle" axis="1 0 0" range="-10 30"/>  <!-- + = elevation (shoulder up) -->
          <joint name="l_clavicle_prot" class="clavicle" axis="0 0 -1" range="-20 20"/>  <!-- + = protraction (shoulder forward) -->
          <geom type="capsule" fromto="0 0 0 -0.04 0.165 0.0165" size="0.012" mass="0.2"/>
          <geom name="l_shoulder" type="sphere" pos="-0.04 0.165 0.0165" size="0.045" mass="0.2"/>
          <!-- upper arm: origin at the glenohumeral joint. Order: flexion, then abduction about the flexed x axis, then rotation about the arm. -->
          <!-- Ranges: AAOS / Soucie et al. 2011 (flexion 180, extension 60, abduction 180, adduction 30, rotation 90 / 90). -->
          <body name="l_upper_arm" pos="-0.04 0.165 0.0165">
            <joint name="l_shoulder_flex" class="shoulder" axis="0 -1 0" range="-60 180"/>  <!-- + = flexion (arm forward/up), - = extension -->
            <joint name="l_shoulder_abd" class="shoulder" axis="1 0 0" range="-30 180"/>  <!-- + = abduction (arm out sideways), - = adduction -->
            <joint name="l_shoulder_rot" class="shoulder" axis="0 0 -1" range="-90 90"/>  <!-- + = internal (medial) rotation, - = external -->
            <geom type="capsule" fromto="0 0 -0.05 0 0 -0.29" size="0.04" mass="1.96"/>
            <!-- forearm: origin at the elbow. AAOS elbow flexion 0-150. -->
            <body name="l_forearm" pos="0 0 -0.3255">
              <joint name="l_elbow" class="elbow" axis="0 -1 0" range="0 150"/>  <!-- + = flexion -->
              <geom type="capsule" fromto="0 0 -0.01 0 0 -0.13" size="0.033" mass="0.7"/>
              <!-- forearm twist bone (in series): origin AT THE WRIST; pronation/supination about the forearm axis. AAOS / Soucie 2011: ~80-90 each way. Carries the distal half of the forearm. -->
              <body name="l_forearm_twist" pos="0 0 -0.2555">
                <joint name="l_forearm_twist" class="forearm" axis="0 0 -1" range="-85 85"/>  <!-- + = pronation (palm turns backward), - = supination -->
                <geom type="capsule" fromto="0 0 0.125 0 0 0.02" size="0.026" mass="0.42"/>
                <!-- hand: origin at the wrist (same point as the twist bone). Palm faces -y on the left hand (the thigh), thumb forward (+x). -->
                <!-- Ranges: AAOS (flexion 80, extension 70, radial deviation 20, ulnar deviation 30; Soucie 2011 ~35 ulnar). -->
                <body name="l_hand" pos="0 0 0">
                  <joint name="l_wrist_flex" class="forearm" axis="-1 0 0" range="-70 80"/>  <!-- + = flexion (toward the palm), - = extension -->
                  <joint name="l_wrist_dev" class="forearm" axis="0 1 0" range="-20 35"/>  <!-- + = ulnar deviation (toward the little finger), - = radial -->
                  <geom name="l_palm" class="palm" type="box" pos="-0.0075 0 -0.05" size="0.041 0.015 0.05" mass="0.30"/>
                  <site name="l_palm_center" class="landmark" pos="-0.0075 -0.015 -0.07"/>
                  <!-- thumb: CMC (2 DOF), MCP, IP. Rest direction 0.22 -0.22 -0.95 (down, toward the palm side and radially).
                       Ranges: AAOS (CMC palmar abduction 0-70, extension 20, MCP 0-50, IP 0-80), Kapandji for CMC flexion. -->
                  <body name="l_thumb1" childclass="finger" pos="0.026 -0.01 -0.024">
                    <joint name="l_thumb1_flex" class="finger" axis="-0.1892 0.9461 -0.2629" range="-20 50"/>  <!-- + = CMC flexion (across the palm toward the little finger) -->
                    <joint name="l_thumb1_abd" class="finger" axis="-0.9648 -0.193 -0.1787" range="-15 60"/>  <!-- + = CMC palmar abduction (away from the palm); zero is slightly abducted -->
                    <geom type="capsule" fromto="0.0018 -0.0018 -0.0076 0.0101 -0.0101 -0.0437" size="0.0115" mass="0.015"/>
                    <body name="l_thumb2" pos="0.0101 -0.0101 -0.0437">
                      <joint name="l_thumb2_flex" class="finger" axis="-0.5708 0.761 -0.3084" range="-10 55"/>  <!-- + = MCP flexion -->
                      <geom type="capsule" fromto="0 0 0 0.007 -0.007 -0.0304" size="0.01" mass="0.009"/>
                      <body name="l_thumb3" pos="0.007 -0.007 -0.0304">
                        <joint name="l_thumb3_flex" class="finger" axis="-0.5708 0.761 -0.3084" range="-15 80"/>  <!-- + = IP flexion -->
                        <geom type="capsule" fromto="0 0 0 0.004 -0.004 -0.0171" size="0.009" mass="0.006"/>
                        <site name="l_thumb_tip" class="landmark" pos="0.0059 -0.0059 -0.0257"/>
                      </body>
                    </body>
                  </body>
                  <!-- fingers: MCP flexion + abduction, PIP, DIP. Ranges: AAOS / Hume et al. 1990 (MCP 0-90, hyperextension ~20, PIP 0-110, DIP 0-80). -->
                  <body name="l_index1" childclass="finger" pos="0.021 0 -0.097">
                    <joint name="l_index1_flex" class="finger" axis="-1 0 0" range="-20 90"/>  <!-- + = MCP flexion -->
                    <joint name="l_index1_abd" class="finger" axis="0 -1 0" range="-10 20"/>  <!-- + = MCP abduction (spread away from the middle finger) -->
                    <geom type="capsule" fromto="0 0 0 0 0 -0.042" size="0.009" mass="0.013"/>
                    <body name="l_index2" pos="0 0 -0.042">
                      <joint name="l_index2_flex" class="finger" axis="-1 0 0" range="0 110"/>  <!-- + = PIP flexion -->
                      <geom type="capsule" fromto="0 0 0 0 0 -0.025" size="0.008" mass="0.007"/>
                      <body name="l_index3" pos="0 0 -0.025">
                        <joint name="l_index3_flex" class="finger" axis="-1 0 0" range="0 80"/>  <!-- + = DIP flexion -->
                        <geom type="capsule" fromto="0 0 -0.002 0 0 -0.0128" size="0.0072" mass="0.005"/>
                        <site name="l_index_tip" class="landmark" pos="0 0 -0.02"/>
                      </body>
                    </body>
                  </body>
                  <body name="l_middle1" childclass="finger" pos="0 0 -0.1">
                    <joint name="l_middle1_flex" class="finger" axis="-1 0 0" range="-20 90"/>  <!-- + = MCP flexion -->
                    <joint name="l_middle1_abd" class="finger" axis="0 -1 0" range="-10 20"/>  <!-- + = MCP radial deviation -->
                    <geom type="capsule" fromto="0 0 0 0 0 -0.044" size="0.009" mass="0.014"/>
                    <body name="l_middle2" pos="0 0 -0.044">
                      <joint name="l_middle2_flex" class="finger" axis="-1 0 0" range="0 110"/>  <!-- + = PIP flexion -->
                      <geom type="capsule" fromto="0 0 0 0 0 -0.026" size="0.0082" mass="0.008"/>
                      <body name="l_middle3" pos="0 0 -0.026">
                        <joint name="l_middle3_flex" class="finger" axis="-1 0 0" range="0 80"/>  <!-- + = DIP flexion -->
                        <geom type="capsule" fromto="0 0 -0.002 0 0 -0.0116" size="0.0074" mass="0.005"/>
                        <site name="l_middle_tip" class="landmark" pos="0 0 -0.019"/>
                      </body>
                    </body>
                  </body>
                  <body name="l_ring1" childclass="finger" pos="-0.02 0 -0.097">
                    <joint name="l_ring1_flex" class="finger" axis="-1 0 0" range="-20 90"/>  <!-- + = MCP flexion -->
                    <joint name="l_ring1_abd" class="finger" axis="0 1 0" range="-10 20"/>  <!-- + = MCP abduction (spread away from the middle finger) -->
                    <geom type="capsule" fromto="0 0 0 0 0 -0.041" size="0.0088" mass="0.012"/>
                    <body name="l_ring2" pos="0 0 -0.041">
                      <joint name="l_ring2_flex" class="finger" axis="-1 0 0" range="0 110"/>  <!-- + = PIP flexion -->
                      <geom type="capsule" fromto="0 0 0 0 0 -0.025" size="0.0078" mass="0.007"/>
                      <body name="l_ring3" pos="0 0 -0.025">
                        <joint name="l_ring3_flex" class="finger" axis="-1 0 0" range="0 80"/>  <!-- + = DIP flexion -->
                        <geom type="capsule" fromto="0 0 -0.002 0 0 -0.012" size="0.007" mass="0.004"/>
                        <site name="l_ring_tip" class="landmark" pos="0 0 -0.019"/>
                      </body>
                    </body>
                  </body>
                  <body name="l_little1" childclass="finger" pos="-0.039 0 -0.09">
                    <joint name="l_little1_flex" class="finger" axis="-1 0 0" range="-20 90"/>  <!-- + = MCP flexion -->
                    <joint name="l_little1_abd" class="finger" axis="0 1 0" range="-10 20"/>  <!-- + = MCP abduction (spread away from the middle finger) -->
                    <geom type="capsule" fromto="0 0 0 0 0 -0.033" size="0.0078" mass="0.008"/>
                    <body name="l_little2" pos="0 0 -0.033">
                      <joint name="l_little2_flex" class="finger" axis="-1 0 0" range="0 110"/>  <!-- + = PIP flexion -->
                      <geom type="capsule" fromto="0 0 0 0 0 -0.019" size="0.007" mass="0.004"/>
                      <body name="l_little3" pos="0 0 -0.019">
                        <joint name="l_little3_flex" class="finger" axis="-1 0 0" range="0 80"/>  <!-- + = DIP flexion -->
                        <geom type="capsule" fromto="0 0 -0.002 0 0 -0.0106" size="0.0064" mass="0.003"/>
                        <site name="l_little_tip" class="landmark" pos="0 0 -0.017"/>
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
  </body>
  <!-- ===== right leg. Ranges: AAOS (hip flexion 120, extension 30, abduction 45, adduction 30, rotation 45/45; knee 0-135; ankle dorsiflexion 20, plantarflexion 50; inversion 35, eversion 15). ===== -->
  <body name="r_thigh" pos="0 -0.085 -0.03">
    <joint name="r_hip_flex" class="hip" axis="0 -1 0" range="-30 120"/>  <!-- + = flexion (thigh forward) -->
    <joint name="r_hip_abd" class="hip" axis="-1 0 0" range="-30 45"/>  <!-- + = abduction (thigh out sideways) -->
    <joint name="r_hip_rot" class="hip" axis="0 0 1" range="-45 45"/>  <!-- + = internal rotation -->
    <geom type="capsule" fromto="0 0 -0.02 0 0 -0.4" size="0.07" mass="7"/>
    <body name="r_shin" pos="0 0 -0.43">
      <joint name="r_knee" class="knee" axis="0 1 0" range="0 135"/>  <!-- + = flexion (shin backward) -->
      <geom type="capsule" fromto="0 0 -0.02 0 0 -0.38" size="0.05" mass="3.255"/>
      <body name="r_foot" pos="0 0 -0.43">
        <joint name="r_ankle_flex" class="ankle" axis="0 -1 0" range="-50 20"/>  <!-- + = dorsiflexion (toes up), - = plantarflexion -->
        <joint name="r_ankle_inv" class="ankle" axis="1 0 0" range="-15 35"/>  <!-- + = inversion (sole turns inward), - = eversion -->
        <geom name="r_sole" type="box" pos="0.0625 0 -0.039" size="0.1325 0.045 0.029" mass="1.015"/>
      </body>
    </body>
  </body>
  <!-- ===== left leg. Ranges: AAOS (hip flexion 120, extension 30, abduction 45, adduction 30, rotation 45/45; knee 0-135; ankle dorsiflexion 20, plantarflexion 50; inversion 35, eversion 15). ===== -->
  <body name="l_thigh" pos="0 0.085 -0.03">
    <joint name="l_hip_flex" class="hip" axis="0 -1 0" range="-30 120"/>  <!-- + = flexion (thigh forward) -->
    <joint name="l_hip_abd" class="hip" axis="1 0 0" range="-30 45"/>  <!-- + = abduction (thigh out sideways) -->
    <joint name="l_hip_rot" class="hip" axis="0 0 -1" range="-45 45"/>  <!-- + = internal rotation -->
    <geom type="capsule" fromto="0 0 -0.02 0 0 -0.4" size="0.07" mass="7"/>
    <body name="l_shin" pos="0 0 -0.43">
      <joint name="l_knee" class="knee" axis="0 1 0" range="0 135"/>  <!-- + = flexion (shin backward) -->
      <geom type="capsule" fromto="0 0 -0.02 0 0 -0.38" size="0.05" mass="3.255"/>
      <body name="l_foot" pos="0 0 -0.43">
        <joint name="l_ankle_flex" class="ankle" axis="0 -1 0" range="-50 20"/>  <!-- + = dorsiflexion (toes up), - = plantarflexion -->
        <joint name="l_ankle_inv" class="ankle" axis="-1 0 0" range="-15 35"/>  <!-- + = inversion (sole turns inward), - = eversion -->
        <geom name="l_sole" type="box" pos="0.0625 0 -0.039" size="0.1325 0.045 0.029" mass="1.015"/>
      </body>
    </body>
  </body>
</mujoco>
