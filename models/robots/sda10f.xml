<!--
  Yaskawa Motoman SDA10F dual-arm robot: rotating torso + two 7-DOF arms (15 DOF).
  Written for this project from the public kinematic description in the ros-industrial
  motoman_sda10f_support URDF xacros (sda10f_macro, common_torso_macro, arm_macro; current
  frames): joint origins, axes, position limits and velocity limits are copied as published.
  Frames follow the URDF: each body frame sits at its joint; the joint axis is given in the child
  frame, +z or -z with the arm's reflect sign (left +1, right -1). Body euler angles are the URDF
  rpy values (compiler eulerseq="XYZ": fixed axes X, Y, Z). The mimic joint torso_joint_b2
  (a ROS driver artifact without geometry) is left out.

  Kinematic check (FK of the table): at q = 0 the arms stick straight out sideways at z = 1.2;
  the left flange is at (0.1, 1.14, 1.2) with z along +y, the right at (0.1, -1.14, 1.2), z along -y.

  ESTIMATES (nothing below is published by Yaskawa or in the URDF):
  - Inertials: the URDF has none. Each link's <inertial> was computed from its collision
    primitives at a uniform density: 500 kg/m^3 for the arm links (hollow castings with motors;
    about 18 kg per arm), 1200 kg/m^3 for the torso (41 kg), 1050 kg/m^3 for the pedestal (141 kg;
    218 kg in all). The flange disc gets 0.2 kg.
  - Effort limits (the URDF gives 0 or a placeholder): torso 300 N m; S, L 150; E, U 80; R, B 40;
    T 20. Used as forcerange of every actuator.
  - Acceleration limits (joint user[1]): not published; torso 3 rad/s^2, S-U 5, R-T 8.
  - Collision geometry: primitives fitted to the bounding boxes of the collision meshes (current
    link frames) within about 1 cm, with the joint housings as cylinders (the L housing is
    +-0.092 across). The pedestal tapers from a 0.50 x 0.50 footprint to a 0.24 diameter top;
    it is approximated by six steps, each covering its wider end (up to 2 cm proud).
  - Actuators: a position servo (kp) and a velocity servo (kv) per joint, each clipped to the
    effort estimate. kp / kv: torso 10000 / 1500; S, L 8000 / 400; E, U 4000 / 150; R, B 1500 / 40;
    T 500 / 10. Joint damping 5 / 2 / 1 / 0.5 / 0.2 and armature 0.5 / 0.3 / 0.2 / 0.1 / 0.05 (same
    grouping; the armature stands in for the reflected rotor inertia and keeps the light wrist
    stable at timestep 0.002, implicit). All this project's choices: without feed-forward the
    servos hold the home pose within about 4 mm at the flange (about 6 mm in other poses).
  - Keyframe "home": none is published (q = 0 is arms straight out sideways); this project's
    choice: both arms in front of the robot, elbows bent out to the side, flanges pointing
    forward and down (z about (0.63, 0, -0.77)) at (0.64, +-0.26, 1.02). The same joint values
    on both arms give mirror images (the reflect signs of the axes).

  Conventions for robot files (see models/README.md): one site <arm>_flange per arm, z out of
  the flange; a keyframe "home"; defaults only in named classes.
-->
<mujoco model="sda10f">
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>
  <size nuser_jnt="2"/>

  <default>
    <default class="sda10f">
      <joint axis="0 0 1" damping="1" armature="0.1"/>
      <default class="sda10f_joint_torso">
        <joint damping="5" armature="0.5"/>
      </default>
      <default class="sda10f_joint_sl">
        <joint damping="2" armature="0.3"/>
      </default>
      <default class="sda10f_joint_eu">
        <joint damping="1" armature="0.2"/>
      </default>
      <default class="sda10f_joint_rb">
        <joint damping="0.5" armature="0.1"/>
      </default>
      <default class="sda10f_joint_t">
        <joint damping="0.2" armature="0.05"/>
      </default>
      <default class="sda10f_collision">
        <geom group="3" contype="1" conaffinity="1" rgba="0.8 0.2 0.2 0.4" friction="1 0.005 0.0001"/>
      </default>
      <default class="sda10f_visual">
        <geom group="2" contype="0" conaffinity="0" mass="0"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="sda10f_white" rgba="0.85 0.87 0.9 1" specular="0.4" shininess="0.4"/>
    <material name="sda10f_blue" rgba="0.1 0.3 0.7 1" specular="0.3" shininess="0.3"/>
    <material name="sda10f_dark" rgba="0.25 0.26 0.28 1" specular="0.3"/>
    <material name="sda10f_grey" rgba="0.5 0.5 0.52 1" specular="0.5"/>
  </asset>

  <worldbody>
    <body name="sda10f_base_link" childclass="sda10f">
      <inertial pos="-0.093 0 0.02" mass="10.5" diaginertia="0.22 0.22 0.438"/>
      <geom class="sda10f_collision" type="box" pos="-0.093 0 0.02" size="0.25 0.25 0.02"/>
      <geom class="sda10f_visual" type="box" pos="-0.093 0 0.02" size="0.25 0.25 0.02" material="sda10f_dark"/>
      <body name="sda10f_torso_base_link" pos="0 0 1.2">
        <inertial pos="-0.0625 0 -0.836" mass="131" fullinertia="8.52 8.59 3.82 0 -0.669 0"/>
        <geom class="sda10f_collision" type="box" pos="-0.089 0 -1.089" size="0.244 0.244 0.071"/>
        <geom class="sda10f_collision" type="box" pos="-0.074 0 -0.947" size="0.223 0.223 0.071"/>
        <geom class="sda10f_collision" type="box" pos="-0.059 0 -0.805" size="0.203 0.203 0.071"/>
        <geom class="sda10f_collision" type="box" pos="-0.044 0 -0.662" size="0.182 0.182 0.071"/>
        <geom class="sda10f_collision" type="cylinder" fromto="-0.030 0 -0.591 -0.030 0 -0.449" size="0.161"/>
        <geom class="sda10f_collision" type="cylinder" fromto="-0.015 0 -0.449 -0.015 0 -0.307" size="0.141"/>
        <geom class="sda10f_visual" type="box" pos="-0.089 0 -1.089" size="0.244 0.244 0.071" material="sda10f_dark"/>
        <geom class="sda10f_visual" type="box" pos="-0.074 0 -0.947" size="0.223 0.223 0.071" material="sda10f_dark"/>
        <geom class="sda10f_visual" type="box" pos="-0.059 0 -0.805" size="0.203 0.203 0.071" material="sda10f_dark"/>
        <geom class="sda10f_visual" type="box" pos="-0.044 0 -0.662" size="0.182 0.182 0.071" material="sda10f_dark"/>
        <geom class="sda10f_visual" type="cylinder" fromto="-0.030 0 -0.591 -0.030 0 -0.449" size="0.161" material="sda10f_dark"/>
        <geom class="sda10f_visual" type="cylinder" fromto="-0.015 0 -0.449 -0.015 0 -0.307" size="0.141" material="sda10f_dark"/>
        <body name="sda10f_torso_link_b1">
          <joint name="torso_joint_b1" class="sda10f_joint_torso" range="-2.96706 2.96706" user="2.26893 3"/>
          <inertial pos="0.0401 0 -0.0606" mass="41" fullinertia="0.838 0.986 0.577 0 -0.0751 0"/>
          <geom class="sda10f_collision" type="cylinder" fromto="0 0 -0.32 0 0 -0.17" size="0.12"/>
          <geom class="sda10f_collision" type="box" pos="0.05 0 -0.015" size="0.17 0.13 0.155"/>
          <geom class="sda10f_visual" type="cylinder" fromto="0 0 -0.32 0 0 -0.17" size="0.12" material="sda10f_blue"/>
          <geom class="sda10f_visual" type="box" pos="0.05 0 -0.015" size="0.17 0.13 0.155" material="sda10f_white"/>
          <body name="arm_left_link_1_s" pos="0.1 0.265 0" euler="1.5707963267948966 0 0">
            <joint name="arm_left_joint_1_s" class="sda10f_joint_sl" axis="0 0 -1" range="-3.141592653589793 3.141592653589793" user="2.96706 5"/>
            <inertial pos="0 -0.00482 0.0228" mass="4.68" fullinertia="0.0269 0.0243 0.0193 0 0 -0.000515"/>
            <geom class="sda10f_collision" type="capsule" fromto="0 0 0 0 0 0.088" size="0.087"/>
            <geom class="sda10f_collision" type="cylinder" fromto="0 -0.105 0 0 0.085 0" size="0.087"/>
            <geom class="sda10f_visual" type="capsule" fromto="0 0 0 0 0 0.088" size="0.087" material="sda10f_white"/>
            <geom class="sda10f_visual" type="cylinder" fromto="0 -0.105 0 0 0.085 0" size="0.087" material="sda10f_blue"/>
            <body name="arm_left_link_2_l" pos="0 0 0" euler="-1.5707963267948966 0 0">
              <joint name="arm_left_joint_2_l" class="sda10f_joint_sl" axis="0 0 -1" range="-1.91986 1.91986" user="2.96706 5"/>
              <inertial pos="0 0.0347 0.016" mass="4.35" fullinertia="0.029 0.0154 0.0285 0 0 0.00132"/>
              <geom class="sda10f_collision" type="cylinder" fromto="0 0 -0.066 0 0 0.1" size="0.092"/>
              <geom class="sda10f_collision" type="capsule" fromto="0 0 0.025 0 0.141 0.005" size="0.075"/>
              <geom class="sda10f_visual" type="cylinder" fromto="0 0 -0.066 0 0 0.1" size="0.092" material="sda10f_blue"/>
              <geom class="sda10f_visual" type="capsule" fromto="0 0 0.025 0 0.141 0.005" size="0.075" material="sda10f_white"/>
              <body name="arm_left_link_3_e" pos="0 0.36 0" euler="1.5707963267948966 0 0">
                <joint name="arm_left_joint_3_e" class="sda10f_joint_eu" axis="0 0 -1" range="-2.96706 2.96706" user="2.96706 5"/>
                <inertial pos="0 0.00363 0.033" mass="2.61" fullinertia="0.0128 0.0119 0.00665 0 0 0.000311"/>
                <geom class="sda10f_collision" type="capsule" fromto="0 0 0 0 0 0.115" size="0.068"/>
                <geom class="sda10f_collision" type="cylinder" fromto="0 -0.068 0 0 0.085 0" size="0.068"/>
                <geom class="sda10f_visual" type="capsule" fromto="0 0 0 0 0 0.115" size="0.068" material="sda10f_white"/>
                <geom class="sda10f_visual" type="cylinder" fromto="0 -0.068 0 0 0.085 0" size="0.068" material="sda10f_blue"/>
                <body name="arm_left_link_4_u" pos="0 0 0" euler="-1.5707963267948966 0 0">
                  <joint name="arm_left_joint_4_u" class="sda10f_joint_eu" range="-2.35619 2.35619" user="2.96706 5"/>
                  <inertial pos="0 0.0562 -0.00938" mass="2.84" fullinertia="0.0211 0.00656 0.0208 0 0 -0.00106"/>
                  <geom class="sda10f_collision" type="cylinder" fromto="0 0 -0.08 0 0 0.055" size="0.071"/>
                  <geom class="sda10f_collision" type="capsule" fromto="0 0 -0.015 0 0.18 0" size="0.065"/>
                  <geom class="sda10f_visual" type="cylinder" fromto="0 0 -0.08 0 0 0.055" size="0.071" material="sda10f_blue"/>
                  <geom class="sda10f_visual" type="capsule" fromto="0 0 -0.015 0 0.18 0" size="0.065" material="sda10f_white"/>
                  <body name="arm_left_link_5_r" pos="0 0.36 0" euler="1.5707963267948966 0 0">
                    <joint name="arm_left_joint_5_r" class="sda10f_joint_rb" range="-3.141592653589793 3.141592653589793" user="3.49066 8"/>
                    <inertial pos="0 -0.00342 0.0278" mass="1.61" fullinertia="0.0057 0.00529 0.00298 0 0 -0.000153"/>
                    <geom class="sda10f_collision" type="capsule" fromto="0 0 0 0 0 0.097" size="0.058"/>
                    <geom class="sda10f_collision" type="cylinder" fromto="0 -0.073 0 0 0.057 0" size="0.058"/>
                    <geom class="sda10f_visual" type="capsule" fromto="0 0 0 0 0 0.097" size="0.058" material="sda10f_white"/>
                    <geom class="sda10f_visual" type="cylinder" fromto="0 -0.073 0 0 0.057 0" size="0.058" material="sda10f_blue"/>
                    <body name="arm_left_link_6_b" pos="0 0 0" euler="-1.5707963267948966 0 0">
                      <joint name="arm_left_joint_6_b" class="sda10f_joint_rb" range="-1.91986 1.91986" user="3.49066 8"/>
                      <inertial pos="0 0.0275 0.00673" mass="1.56" fullinertia="0.00543 0.00283 0.00505 0 0 0.00025"/>
                      <geom class="sda10f_collision" type="cylinder" fromto="0 0 -0.055 0 0 0.073" size="0.058"/>
                      <geom class="sda10f_collision" type="capsule" fromto="0 0 0.01 0 0.097 0" size="0.057"/>
                      <geom class="sda10f_visual" type="cylinder" fromto="0 0 -0.055 0 0 0.073" size="0.058" material="sda10f_blue"/>
                      <geom class="sda10f_visual" type="capsule" fromto="0 0 0.01 0 0.097 0" size="0.057" material="sda10f_white"/>
                      <body name="arm_left_link_7_t" pos="0 0.155 0" euler="-1.5707963267948966 0 0">
                        <joint name="arm_left_joint_7_t" class="sda10f_joint_t" axis="0 0 -1" range="-3.141592653589793 3.141592653589793" user="6.98132 8"/>
                        <inertial pos="0 0 -0.00685" mass="0.2" diaginertia="8.31e-05 8.31e-05 0.00016"/>
                        <geom class="sda10f_collision" type="cylinder" fromto="0 0 -0.0137 0 0 0" size="0.04"/>
                        <geom class="sda10f_visual" type="cylinder" fromto="0 0 -0.0137 0 0 0" size="0.04" material="sda10f_grey"/>
                        <!-- link_tool0 (rpy 0 0 pi from link_7_t): the flange face, z out of the tool. -->
                        <site name="left_flange" pos="0 0 0" euler="0 0 3.141592653589793" size="0.01" rgba="0 0 1 1" group="4"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
          <body name="arm_right_link_1_s" pos="0.1 -0.265 0" euler="1.5707963267948966 0 -3.141592653589793">
            <joint name="arm_right_joint_1_s" class="sda10f_joint_sl" range="-3.141592653589793 3.141592653589793" user="2.96706 5"/>
            <inertial pos="0 -0.00482 0.0228" mass="4.68" fullinertia="0.0269 0.0243 0.0193 0 0 -0.000515"/>
            <geom class="sda10f_collision" type="capsule" fromto="0 0 0 0 0 0.088" size="0.087"/>
            <geom class="sda10f_collision" type="cylinder" fromto="0 -0.105 0 0 0.085 0" size="0.087"/>
            <geom class="sda10f_visual" type="capsule" fromto="0 0 0 0 0 0.088" size="0.087" material="sda10f_white"/>
            <geom class="sda10f_visual" type="cylinder" fromto="0 -0.105 0 0 0.085 0" size="0.087" material="sda10f_blue"/>
            <body name="arm_right_link_2_l" pos="0 0 0" euler="-1.5707963267948966 0 0">
              <joint name="arm_right_joint_2_l" class="sda10f_joint_sl" range="-1.91986 1.91986" user="2.96706 5"/>
              <inertial pos="0 0.0347 0.016" mass="4.35" fullinertia="0.029 0.0154 0.0285 0 0 0.00132"/>
              <geom class="sda10f_collision" type="cylinder" fromto="0 0 -0.066 0 0 0.1" size="0.092"/>
              <geom class="sda10f_collision" type="capsule" fromto="0 0 0.025 0 0.141 0.005" size="0.075"/>
              <geom class="sda10f_visual" type="cylinder" fromto="0 0 -0.066 0 0 0.1" size="0.092" material="sda10f_blue"/>
              <geom class="sda10f_visual" type="capsule" fromto="0 0 0.025 0 0.141 0.005" size="0.075" material="sda10f_white"/>
              <body name="arm_right_link_3_e" pos="0 0.36 0" euler="1.5707963267948966 0 0">
                <joint name="arm_right_joint_3_e" class="sda10f_joint_eu" range="-2.96706 2.96706" user="2.96706 5"/>
                <inertial pos="0 0.00363 0.033" mass="2.61" fullinertia="0.0128 0.0119 0.00665 0 0 0.000311"/>
                <geom class="sda10f_collision" type="capsule" fromto="0 0 0 0 0 0.115" size="0.068"/>
                <geom class="sda10f_collision" type="cylinder" fromto="0 -0.068 0 0 0.085 0" size="0.068"/>
                <geom class="sda10f_visual" type="capsule" fromto="0 0 0 0 0 0.115" size="0.068" material="sda10f_white"/>
                <geom class="sda10f_visual" type="cylinder" fromto="0 -0.068 0 0 0.085 0" size="0.068" material="sda10f_blue"/>
                <body name="arm_right_link_4_u" pos="0 0 0" euler="-1.5707963267948966 0 0">
                  <joint name="arm_right_joint_4_u" class="sda10f_joint_eu" axis="0 0 -1" range="-2.35619 2.35619" user="2.96706 5"/>
                  <inertial pos="0 0.0562 -0.00938" mass="2.84" fullinertia="0.0211 0.00656 0.0208 0 0 -0.00106"/>
                  <geom class="sda10f_collision" type="cylinder" fromto="0 0 -0.08 0 0 0.055" size="0.071"/>
                  <geom class="sda10f_collision" type="capsule" fromto="0 0 -0.015 0 0.18 0" size="0.065"/>
                  <geom class="sda10f_visual" type="cylinder" fromto="0 0 -0.08 0 0 0.055" size="0.071" material="sda10f_blue"/>
                  <geom class="sda10f_visual" type="capsule" fromto="0 0 -0.015 0 0.18 0" size="0.065" material="sda10f_white"/>
                  <body name="arm_right_link_5_r" pos="0 0.36 0" euler="1.5707963267948966 0 0">
                    <joint name="arm_right_joint_5_r" class="sda10f_joint_rb" axis="0 0 -1" range="-3.141592653589793 3.141592653589793" user="3.49066 8"/>
                    <inertial pos="0 -0.00342 0.0278" mass="1.61" fullinertia="0.0057 0.00529 0.00298 0 0 -0.000153"/>
                    <geom class="sda10f_collision" type="capsule" fromto="0 0 0 0 0 0.097" size="0.058"/>
                    <geom class="sda10f_collision" type="cylinder" fromto="0 -0.073 0 0 0.057 0" size="0.058"/>
                    <geom class="sda10f_visual" type="capsule" fromto="0 0 0 0 0 0.097" size="0.058" material="sda10f_white"/>
                    <geom class="sda10f_visual" type="cylinder" fromto="0 -0.073 0 0 0.057 0" size="0.058" material="sda10f_blue"/>
                    <body name="arm_right_link_6_b" pos="0 0 0" euler="-1.5707963267948966 0 0">
                      <joint name="arm_right_joint_6_b" class="sda10f_joint_rb" axis="0 0 -1" range="-1.91986 1.91986" user="3.49066 8"/>
                      <inertial pos="0 0.0275 0.00673" mass="1.56" fullinertia="0.00543 0.00283 0.00505 0 0 0.00025"/>
                      <geom class="sda10f_collision" type="cylinder" fromto="0 0 -0.055 0 0 0.073" size="0.058"/>
                      <geom class="sda10f_collision" type="capsule" fromto="0 0 0.01 0 0.097 0" size="0.057"/>
                      <geom class="sda10f_visual" type="cylinder" fromto="0 0 -0.055 0 0 0.073" size="0.058" material="sda10f_blue"/>
                      <geom class="sda10f_visual" type="capsule" fromto="0 0 0.01 0 0.097 0" size="0.057" material="sda10f_white"/>
                      <body name="arm_right_link_7_t" pos="0 0.155 0" euler="-1.5707963267948966 0 0">
                        <joint name="arm_right_joint_7_t" class="sda10f_joint_t" range="-3.141592653589793 3.141592653589793" user="6.98132 8"/>
                        <inertial pos="0 0 -0.00685" mass="0.2" diaginertia="8.31e-05 8.31e-05 0.00016"/>
                        <geom class="sda10f_collision" type="cylinder" fromto="0 0 -0.0137 0 0 0" size="0.04"/>
                        <geom class="sda10f_visual" type="cylinder" fromto="0 0 -0.0137 0 0 0" size="0.04" material="sda10f_grey"/>
                        <!-- link_tool0 (rpy 0 0 pi from link_7_t): the flange face, z out of the tool. -->
                        <site name="right_flange" pos="0 0 0" euler="0 0 3.141592653589793" size="0.01" rgba="0 0 1 1" group="4"/>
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
  </worldbody>

  <contact>
    <!-- The torso turns on top of the pedestal (its hub sits inside the pedestal's top), and
         both are children of bodies welded to the world, which MuJoCo does not filter. -->
    <exclude body1="sda10f_torso_base_link" body2="sda10f_torso_link_b1"/>
  </contact>

  <actuator>
    <!-- kp, kv and forcerange are estimates (see the header). -->
    <position name="torso_joint_b1_pos" joint="torso_joint_b1" kp="10000" ctrlrange="-2.96706 2.96706" forcerange="-300 300"/>
    <position name="arm_left_joint_1_s_pos" joint="arm_left_joint_1_s" kp="8000" ctrlrange="-3.141592653589793 3.141592653589793" forcerange="-150 150"/>
    <position name="arm_left_joint_2_l_pos" joint="arm_left_joint_2_l" kp="8000" ctrlrange="-1.91986 1.91986" forcerange="-150 150"/>
    <position name="arm_left_joint_3_e_pos" joint="arm_left_joint_3_e" kp="4000" ctrlrange="-2.96706 2.96706" forcerange="-80 80"/>
    <position name="arm_left_joint_4_u_pos" joint="arm_left_joint_4_u" kp="4000" ctrlrange="-2.35619 2.35619" forcerange="-80 80"/>
    <position name="arm_left_joint_5_r_pos" joint="arm_left_joint_5_r" kp="1500" ctrlrange="-3.141592653589793 3.141592653589793" forcerange="-40 40"/>
    <position name="arm_left_joint_6_b_pos" joint="arm_left_joint_6_b" kp="1500" ctrlrange="-1.91986 1.91986" forcerange="-40 40"/>
    <position name="arm_left_joint_7_t_pos" joint="arm_left_joint_7_t" kp="500" ctrlrange="-3.141592653589793 3.141592653589793" forcerange="-20 20"/>
    <position name="arm_right_joint_1_s_pos" joint="arm_right_joint_1_s" kp="8000" ctrlrange="-3.141592653589793 3.141592653589793" forcerange="-150 150"/>
    <position name="arm_right_joint_2_l_pos" joint="arm_right_joint_2_l" kp="8000" ctrlrange="-1.91986 1.91986" forcerange="-150 150"/>
    <position name="arm_right_joint_3_e_pos" joint="arm_right_joint_3_e" kp="4000" ctrlrange="-2.96706 2.96706" forcerange="-80 80"/>
    <position name="arm_right_joint_4_u_pos" joint="arm_right_joint_4_u" kp="4000" ctrlrange="-2.35619 2.35619" forcerange="-80 80"/>
    <position name="arm_right_joint_5_r_pos" joint="arm_right_joint_5_r" kp="1500" ctrlrange="-3.141592653589793 3.141592653589793" forcerange="-40 40"/>
    <position name="arm_right_joint_6_b_pos" joint="arm_right_joint_6_b" kp="1500" ctrlrange="-1.91986 1.91986" forcerange="-40 40"/>
    <position name="arm_right_joint_7_t_pos" joint="arm_right_joint_7_t" kp="500" ctrlrange="-3.141592653589793 3.141592653589793" forcerange="-20 20"/>
    <velocity name="torso_joint_b1_vel" joint="torso_joint_b1" kv="1500" ctrlrange="-2.26893 2.26893" forcerange="-300 300"/>
    <velocity name="arm_left_joint_1_s_vel" joint="arm_left_joint_1_s" kv="400" ctrlrange="-2.96706 2.96706" forcerange="-150 150"/>
    <velocity name="arm_left_joint_2_l_vel" joint="arm_left_joint_2_l" kv="400" ctrlrange="-2.96706 2.96706" forcerange="-150 150"/>
    <velocity name="arm_left_joint_3_e_vel" joint="arm_left_joint_3_e" kv="150" ctrlrange="-2.96706 2.96706" forcerange="-80 80"/>
    <velocity name="arm_left_joint_4_u_vel" joint="arm_left_joint_4_u" kv="150" ctrlrange="-2.96706 2.96706" forcerange="-80 80"/>
    <velocity name="arm_left_joint_5_r_vel" joint="arm_left_joint_5_r" kv="40" ctrlrange="-3.49066 3.49066" forcerange="-40 40"/>
    <velocity name="arm_left_joint_6_b_vel" joint="arm_left_joint_6_b" kv="40" ctrlrange="-3.49066 3.49066" forcerange="-40 40"/>
    <velocity name="arm_left_joint_7_t_vel" joint="arm_left_joint_7_t" kv="10" ctrlrange="-6.98132 6.98132" forcerange="-20 20"/>
    <velocity name="arm_right_joint_1_s_vel" joint="arm_right_joint_1_s" kv="400" ctrlrange="-2.96706 2.96706" forcerange="-150 150"/>
    <velocity name="arm_right_joint_2_l_vel" joint="arm_right_joint_2_l" kv="400" ctrlrange="-2.96706 2.96706" forcerange="-150 150"/>
    <velocity name="arm_right_joint_3_e_vel" joint="arm_right_joint_3_e" kv="150" ctrlrange="-2.96706 2.96706" forcerange="-80 80"/>
    <velocity name="arm_right_joint_4_u_vel" joint="arm_right_joint_4_u" kv="150" ctrlrange="-2.96706 2.96706" forcerange="-80 80"/>
    <velocity name="arm_right_joint_5_r_vel" joint="arm_right_joint_5_r" kv="40" ctrlrange="-3.49066 3.49066" forcerange="-40 40"/>
    <velocity name="arm_right_joint_6_b_vel" joint="arm_right_joint_6_b" kv="40" ctrlrange="-3.49066 3.49066" forcerange="-40 40"/>
    <velocity name="arm_right_joint_7_t_vel" joint="arm_right_joint_7_t" kv="10" ctrlrange="-6.98132 6.98132" forcerange="-20 20"/>
  </actuator>

  <keyframe>
    <!-- This project's choice (none is published): torso 0; left S L E U R B T; right the same. -->
    <key name="home" qpos="0  0.45 0.7 -0.4 -1.8 0.8 1.2 0  0.45 0.7 -0.4 -1.8 0.8 1.2 0"/>
  </keyframe>
</mujoco>
