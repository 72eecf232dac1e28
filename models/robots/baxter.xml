<!--
  Rethink Robotics Baxter, torso and head fixed, two 7-DOF arms (s0 s1 e0 e1 w0 w1 w2).
  Written for this project from the public kinematic description: joint origins, axes, position
  limits, velocity limits, efforts, damping and inertials as published in Rethink Robotics'
  Baxter URDF (RethinkRobotics/baxter_common, baxter_description/urdf/baxter.urdf). No mesh and
  no text of that package is used here.
  Frames follow the URDF: each body frame sits at its joint, every joint turns about local z,
  and a body's euler is the URDF rpy (compiler eulerseq="XYZ": fixed axes X, Y, Z). The robot's
  base frame is Baxter's `base` = `torso` frame; it sits 0.93 m above the floor on the pedestal.
  The head pan joint is left out (head fixed, facing forward): 14 joints, right arm first.
  The flange site <arm>_flange is the URDF `<arm>_hand` frame (wrist + 0.11355 along z).

  Estimates (this project's choices, not published):
  - Joint user data = [max velocity rad/s, max acceleration rad/s^2]. Velocities are the URDF
    values; accelerations are not published: 4 rad/s^2 for s0..e1, 8 rad/s^2 for w0..w2.
  - Collision geometry (group 3): primitives fitted to the link-frame bounding boxes of the
    URDF's link meshes, within about 1 cm, covering the S0 bulge and the joint forks and hubs.
    The wrist envelope stops at the flange face (the hand frame), where the end effector
    starts; the W2 mesh box reaches 25 mm further (z 0.139, where Rethink's electric gripper
    base sits), which is left to the end effector. Torso: boxes, the upper one narrowed to the
    navigator panels and cut at 45 deg in front of the arm mounts; pedestal: foot box and
    column cylinder; neck, sonar ring and the head screen housing from the URDF's fixed frames
    (their meshes were not measured).
  - Visual geometry (group 2): the collision shapes, coloured like the real robot (red arm
    shells and screen bezel, black joint hubs, dark torso and screen, grey pedestal).
  - Armature (reflected rotor inertia; not published): 0.2 shoulder, 0.1 elbow, 0.05 wrist
    kg m^2, which keeps the light distal links stable under their servo gains at timestep
    0.002 s with the implicit integrator. Damping 0.7 N m s/rad on every joint is published.
  - Actuators: a position servo (kp) and a velocity servo (kv) per joint, each clamped to the
    published effort (50/100/50/50/15/15/15 N m; together they can reach twice that). kp =
    3000/8000/3000/3000/500/500/300: without gravity feed-forward the servos hold the
    outstretched arm (q = 0, the largest gravity torques: ~56 N m on s1) within about 12 mm at
    the flange and the untucked arm within about 3 mm (tests/test_kinematics_baxter.cc).
    kv = 100/200/60/60/10/10/6 is about critical damping for the arm's inertia. With the
    executor's gravity feed-forward the servos only correct tracking errors.
-->
<mujoco model="baxter">
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>
  <size nuser_jnt="2"/>

  <default>
    <default class="baxter">
      <joint axis="0 0 1" damping="0.7"/>
      <default class="baxter_shoulder">
        <joint armature="0.2"/>
      </default>
      <default class="baxter_elbow">
        <joint armature="0.1"/>
      </default>
      <default class="baxter_wrist">
        <joint armature="0.05"/>
      </default>
      <default class="baxter_collision">
        <geom group="3" contype="1" conaffinity="1" rgba="0.8 0.2 0.2 0.4" friction="1 0.005 0.0001"/>
      </default>
      <default class="baxter_visual">
        <geom group="2" contype="0" conaffinity="0" mass="0"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="baxter_red" rgba="0.62 0.08 0.08 1" specular="0.4" shininess="0.5"/>
    <material name="baxter_black" rgba="0.08 0.08 0.09 1" specular="0.3" shininess="0.3"/>
    <material name="baxter_dark" rgba="0.22 0.22 0.24 1" specular="0.3" shininess="0.3"/>
    <material name="baxter_grey" rgba="0.55 0.56 0.58 1" specular="0.3" shininess="0.3"/>
    <material name="baxter_screen" rgba="0.02 0.03 0.05 1" specular="0.9" shininess="0.9"/>
  </asset>

  <worldbody>
    <!-- base = torso frame. Static bodies: their inertials are the URDF's, for completeness. -->
    <body name="baxter_torso" childclass="baxter">
      <inertial pos="0 0 0" mass="35.336455" fullinertia="1.849155 1.662671 0.802239 -0.000354 -0.154188 0.003292"/>
      <!-- Torso mesh: x [-0.218, 0.200], y +-0.336 (the shoulder collars, on the mounts below),
           z [-0.062, 0.875]. Estimates from it and the URDF's fixed frames:
           - the lower torso box (z -0.06 to 0.25);
           - the upper torso (z 0.25 to 0.56): x [-0.22, 0.12], +-0.17 wide (its sides carry
             the navigator panels: URDF *_torso_itb frames at y = +-0.156, facing out), the
             front corners cut at 45 deg, 3 cm behind the arm-mount planes, so that the
             lower shoulders swing past it as on the real robot (arm straight ahead at
             s0 = +-0.79); three boxes;
           - the neck on the head-pan axis (x = 0.06) and the sonar ring around it (URDF
             sonar_ring: r 0.085 at z 0.8265), up to the top of the mesh. -->
      <geom class="baxter_collision" type="box" pos="-0.01 0 0.095" size="0.21 0.21 0.155"/>
      <geom class="baxter_collision" type="box" pos="-0.05 0 0.405" size="0.17 0.0818 0.155"/>
      <geom class="baxter_collision" type="box" pos="-0.0941 0 0.405" size="0.1259 0.17 0.155"/>
      <geom class="baxter_collision" type="box" pos="0.0547 -0.1047 0.405" euler="0 0 0.7854" size="0.0624 0.03 0.155"/>
      <geom class="baxter_collision" type="box" pos="0.0547 0.1047 0.405" euler="0 0 -0.7854" size="0.0624 0.03 0.155"/>
      <geom class="baxter_collision" type="cylinder" fromto="0.06 0 0.56 0.06 0 0.80" size="0.07"/>
      <geom class="baxter_collision" type="cylinder" fromto="0.06 0 0.80 0.06 0 0.875" size="0.09"/>
      <geom class="baxter_visual" type="box" pos="-0.01 0 0.095" size="0.21 0.21 0.155" material="baxter_dark"/>
      <geom class="baxter_visual" type="box" pos="-0.05 0 0.405" size="0.17 0.0818 0.155" material="baxter_dark"/>
      <geom class="baxter_visual" type="box" pos="-0.0941 0 0.405" size="0.1259 0.17 0.155" material="baxter_dark"/>
      <geom class="baxter_visual" type="box" pos="0.0547 -0.1047 0.405" euler="0 0 0.7854" size="0.0624 0.03 0.155" material="baxter_dark"/>
      <geom class="baxter_visual" type="box" pos="0.0547 0.1047 0.405" euler="0 0 -0.7854" size="0.0624 0.03 0.155" material="baxter_dark"/>
      <geom class="baxter_visual" type="box" pos="-0.089 -0.1635 0.389" size="0.05 0.0075 0.04" material="baxter_black"/>
      <geom class="baxter_visual" type="box" pos="-0.089 0.1635 0.389" size="0.05 0.0075 0.04" material="baxter_black"/>
      <geom class="baxter_visual" type="cylinder" fromto="0.06 0 0.56 0.06 0 0.80" size="0.07" material="baxter_black"/>
      <geom class="baxter_visual" type="cylinder" fromto="0.06 0 0.80 0.06 0 0.875" size="0.09" material="baxter_dark"/>

      <body name="baxter_pedestal">
        <inertial pos="0 0 0" mass="60.86397744" fullinertia="5.0635929 6.08689388 4.96191932 0.00103417 0.80199628 0.00105311"/>
        <!-- Pedestal mesh: x [-0.502, 0.417], y +-0.416, z [-0.924, -0.062]: the foot (legs and
             casters) as a box, the column as a cylinder (robosuite uses the same two shapes). -->
        <geom class="baxter_collision" type="box" pos="-0.0425 0 -0.784" size="0.4595 0.416 0.14"/>
        <geom class="baxter_collision" type="cylinder" fromto="0 0 -0.644 0 0 -0.062" size="0.165"/>
        <geom class="baxter_visual" type="box" pos="-0.0425 0 -0.784" size="0.4595 0.416 0.14" material="baxter_grey"/>
        <geom class="baxter_visual" type="cylinder" fromto="0 0 -0.644 0 0 -0.062" size="0.165" material="baxter_grey"/>
      </body>

      <body name="baxter_head" pos="0.06 0 0.686">
        <inertial pos="0 0 0" mass="0.547767" fullinertia="0.004641 0.003295 0.003415 0.000159 0.000242 -0.001324"/>
        <!-- The screen (estimate around the URDF's display: 0.218 x 0.16, centred at head
             (0.120, 0, -0.016), facing forward and 0.44 rad down): its housing as a box
             0.31 x 0.24, 6 cm deep behind the display face. -->
        <geom class="baxter_collision" type="box" pos="0.0974 0 -0.0053" euler="0 0.442 0" size="0.03 0.155 0.12"/>
        <geom class="baxter_visual" type="box" pos="0.0974 0 -0.0053" euler="0 0.442 0" size="0.03 0.155 0.12" material="baxter_red"/>
        <geom class="baxter_visual" type="box" pos="0.1257 0 -0.0185" euler="0 0.442 0" size="0.001 0.109 0.08" material="baxter_screen"/>
        <geom class="baxter_visual" type="cylinder" fromto="0 0 -0.04 0 0 0.04" size="0.05" material="baxter_dark"/>
      </body>

      <!-- ===================== right arm ===================== -->
      <body name="right_arm_mount" pos="0.024645 -0.219645 0.118588" euler="0 0 -0.7854">
        <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
        <!-- The shoulder collar of the torso mesh around the s0 axis (reaches y = -0.336). -->
        <geom class="baxter_collision" type="cylinder" fromto="0.055695 0 -0.07 0.055695 0 0.04" size="0.077"/>
        <geom class="baxter_visual" type="cylinder" fromto="0.055695 0 -0.07 0.055695 0 0.04" size="0.077" material="baxter_black"/>

        <body name="right_upper_shoulder" pos="0.055695 0 0.011038">
          <joint name="right_s0" class="baxter_shoulder" range="-1.70168 1.70168" user="1.5 4"/>
          <inertial pos="0.01783 0.00086 0.19127" mass="5.70044" fullinertia="0.04709102 0.03766976 0.03595988 0.00012788 0.0061487 0.00078087"/>
          <!-- S0 mesh: x [-0.088, 0.135], y +-0.141, z [0.031, 0.369]: the column, its bulge
               (+-0.14 in y at z 0.07-0.16) and the fork around the s1 axle. -->
          <geom class="baxter_collision" type="cylinder" fromto="0 0 0.031 0 0 0.20" size="0.088"/>
          <geom class="baxter_collision" type="capsule" fromto="0 -0.06 0.115 0 0.06 0.115" size="0.081"/>
          <geom class="baxter_collision" type="capsule" fromto="0.069 -0.056 0.284 0.069 0.056 0.284" size="0.085"/>
          <geom class="baxter_visual" type="cylinder" fromto="0 0 0.031 0 0 0.20" size="0.088" material="baxter_red"/>
          <geom class="baxter_visual" type="capsule" fromto="0 -0.06 0.115 0 0.06 0.115" size="0.081" material="baxter_red"/>
          <geom class="baxter_visual" type="capsule" fromto="0.069 -0.056 0.284 0.069 0.056 0.284" size="0.085" material="baxter_red"/>

          <body name="right_lower_shoulder" pos="0.069 0 0.27035" euler="-1.5707963267948966 0 0">
            <joint name="right_s1" class="baxter_shoulder" range="-2.147 1.047" user="1.5 4"/>
            <inertial pos="0.06845 0.00269 -0.00529" mass="3.22698" fullinertia="0.01175209 0.02788598 0.02078749 -0.00030096 0.00207676 -0.00018822"/>
            <!-- S1 mesh: x [-0.073, 0.121], y +-0.076, z +-0.0975: the s1 hub and the e0 boss. -->
            <geom class="baxter_collision" type="cylinder" fromto="0 0 -0.0975 0 0 0.0975" size="0.076"/>
            <geom class="baxter_collision" type="capsule" fromto="0.03 0 0 0.05 0 0" size="0.071"/>
            <geom class="baxter_visual" type="cylinder" fromto="0 0 -0.0975 0 0 0.0975" size="0.076" material="baxter_black"/>
            <geom class="baxter_visual" type="capsule" fromto="0.03 0 0 0.05 0 0" size="0.071" material="baxter_black"/>

            <body name="right_upper_elbow" pos="0.102 0 0" euler="1.5707963267948966 0 1.5707963267948966">
              <joint name="right_e0" class="baxter_elbow" range="-3.05418 3.05418" user="1.5 4"/>
              <inertial pos="-0.00276 0.00132 0.18086" mass="4.31272" fullinertia="0.02661734 0.02844355 0.01248008 0.00029271 0.0039219 0.00108389"/>
              <!-- E0 mesh: x [-0.092, 0.132], y +-0.079, z [0.012, 0.326]: the upper-arm tube
                   and the hub around the e1 axle. -->
              <geom class="baxter_collision" type="capsule" fromto="-0.006 0 0.098 -0.006 0 0.20" size="0.086"/>
              <geom class="baxter_collision" type="capsule" fromto="0.069 -0.015 0.26242 0.069 0.015 0.26242" size="0.064"/>
              <geom class="baxter_visual" type="capsule" fromto="-0.006 0 0.098 -0.006 0 0.20" size="0.086" material="baxter_red"/>
              <geom class="baxter_visual" type="capsule" fromto="0.069 -0.015 0.26242 0.069 0.015 0.26242" size="0.064" material="baxter_red"/>

              <body name="right_lower_elbow" pos="0.069 0 0.26242" euler="-1.5707963267948966 -1.5707963267948966 0">
                <joint name="right_e1" class="baxter_elbow" range="-0.05 2.618" user="1.5 4"/>
                <inertial pos="0.02611 0.00159 -0.01117" mass="2.07206" fullinertia="0.00711583 0.01318228 0.00926852 0.00036036 0.00074595 -0.00019663"/>
                <!-- E1 mesh: x [-0.069, 0.092], y +-0.070, z +-0.095: the e1 fork and the w0 boss. -->
                <geom class="baxter_collision" type="cylinder" fromto="0 0 -0.095 0 0 0.095" size="0.07"/>
                <geom class="baxter_collision" type="capsule" fromto="0 0 0 0.025 0 0" size="0.067"/>
                <geom class="baxter_visual" type="cylinder" fromto="0 0 -0.095 0 0 0.095" size="0.07" material="baxter_black"/>
                <geom class="baxter_visual" type="capsule" fromto="0 0 0 0.025 0 0" size="0.067" material="baxter_black"/>

                <body name="right_upper_forearm" pos="0.10359 0 0" euler="1.5707963267948966 0 1.5707963267948966">
                  <joint name="right_w0" class="baxter_wrist" range="-3.059 3.059" user="4 8"/>
                  <inertial pos="-0.00168 0.0046 0.13952" mass="2.24665" fullinertia="0.01667743 0.01675457 0.00374631 0.00018404 0.00018658 -0.00064732"/>
                  <!-- W0 mesh: x [-0.086, 0.072], y +-0.074, z [-0.018, 0.324]: the forearm tube
                       and the hub around the w1 axle. -->
                  <geom class="baxter_collision" type="capsule" fromto="-0.007 0 0.061 -0.007 0 0.22" size="0.079"/>
                  <geom class="baxter_collision" type="capsule" fromto="0.01 -0.02 0.2707 0.01 0.02 0.2707" size="0.054"/>
                  <geom class="baxter_visual" type="capsule" fromto="-0.007 0 0.061 -0.007 0 0.22" size="0.079" material="baxter_red"/>
                  <geom class="baxter_visual" type="capsule" fromto="0.01 -0.02 0.2707 0.01 0.02 0.2707" size="0.054" material="baxter_red"/>

                  <body name="right_lower_forearm" pos="0.01 0 0.2707" euler="-1.5707963267948966 -1.5707963267948966 0">
                    <joint name="right_w1" class="baxter_wrist" range="-1.5708 2.094" user="4 8"/>
                    <inertial pos="0.06041 0.00697 0.006" mass="1.60979" fullinertia="0.00387607 0.00700538 0.00552755 -0.00044385 -0.00021115 0.00015348"/>
                    <!-- W1 mesh: x [-0.059, 0.168], y [-0.062, 0.059], z [-0.083, 0.086]: the w1
                         fork and the w2 bearing housing. -->
                    <geom class="baxter_collision" type="cylinder" fromto="0 0 -0.083 0 0 0.086" size="0.06"/>
                    <geom class="baxter_collision" type="capsule" fromto="0 0 0 0.106 0 0" size="0.062"/>
                    <geom class="baxter_visual" type="cylinder" fromto="0 0 -0.083 0 0 0.086" size="0.06" material="baxter_black"/>
                    <geom class="baxter_visual" type="capsule" fromto="0 0 0 0.106 0 0" size="0.062" material="baxter_black"/>

                    <body name="right_wrist" pos="0.115975 0 0" euler="1.5707963267948966 0 1.5707963267948966">
                      <joint name="right_w2" class="baxter_wrist" range="-3.059 3.059" user="4 8"/>
                      <inertial pos="0.00198 0.00125 0.01855" mass="0.35093" fullinertia="0.00025289 0.00026886 0.00030741 5.7531e-06 -1.5935e-06 -5.1982e-06"/>
                      <!-- W2 mesh: +-0.0565 x +-0.0565, z [0.054, 0.139]; the envelope ends at
                           the flange face (z 0.11355), where the end effector starts. -->
                      <geom class="baxter_collision" type="cylinder" fromto="0 0 0.054 0 0 0.11355" size="0.0565"/>
                      <geom class="baxter_visual" type="cylinder" fromto="0 0 0.054 0 0 0.105" size="0.0565" material="baxter_dark"/>
                      <geom class="baxter_visual" type="cylinder" fromto="0 0 0.105 0 0 0.11355" size="0.045" material="baxter_grey"/>

                      <body name="right_hand" pos="0 0 0.11355">
                        <inertial pos="0.01093 0.00042 -0.01532" mass="0.19125" fullinertia="0.00017588 0.00021166 0.00023745 1.4707e-06 2.43633e-05 1.7269e-06"/>
                        <!-- The tool flange (URDF right_hand): z out of the flange. -->
                        <site name="right_flange" size="0.01" rgba="0 0 1 1" group="4"/>
                      </body>
                    </body>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>

      <!-- ===================== left arm (same links, mirrored mount) ===================== -->
      <body name="left_arm_mount" pos="0.024645 0.219645 0.118588" euler="0 0 0.7854">
        <inertial pos="0 0 0" mass="0.0001" diaginertia="1e-08 1e-08 1e-08"/>
        <geom class="baxter_collision" type="cylinder" fromto="0.055695 0 -0.07 0.055695 0 0.04" size="0.077"/>
        <geom class="baxter_visual" type="cylinder" fromto="0.055695 0 -0.07 0.055695 0 0.04" size="0.077" material="baxter_black"/>

        <body name="left_upper_shoulder" pos="0.055695 0 0.011038">
          <joint name="left_s0" class="baxter_shoulder" range="-1.70168 1.70168" user="1.5 4"/>
          <inertial pos="0.01783 0.00086 0.19127" mass="5.70044" fullinertia="0.04709102 0.03766976 0.03595988 0.00012788 0.0061487 0.00078087"/>
          <geom class="baxter_collision" type="cylinder" fromto="0 0 0.031 0 0 0.20" size="0.088"/>
          <geom class="baxter_collision" type="capsule" fromto="0 -0.06 0.115 0 0.06 0.115" size="0.081"/>
          <geom class="baxter_collision" type="capsule" fromto="0.069 -0.056 0.284 0.069 0.056 0.284" size="0.085"/>
          <geom class="baxter_visual" type="cylinder" fromto="0 0 0.031 0 0 0.20" size="0.088" material="baxter_red"/>
          <geom class="baxter_visual" type="capsule" fromto="0 -0.06 0.115 0 0.06 0.115" size="0.081" material="baxter_red"/>
          <geom class="baxter_visual" type="capsule" fromto="0.069 -0.056 0.284 0.069 0.056 0.284" size="0.085" material="baxter_red"/>

          <body name="left_lower_shoulder" pos="0.069 0 0.27035" euler="-1.5707963267948966 0 0">
            <joint name="left_s1" class="baxter_shoulder" range="-2.147 1.047" user="1.5 4"/>
            <inertial pos="0.06845 0.00269 -0.00529" mass="3.22698" fullinertia="0.01175209 0.02788598 0.02078749 -0.00030096 0.00207676 -0.00018822"/>
            <geom class="baxter_collision" type="cylinder" fromto="0 0 -0.0975 0 0 0.0975" size="0.076"/>
            <geom class="baxter_collision" type="capsule" fromto="0.03 0 0 0.05 0 0" size="0.071"/>
            <geom class="baxter_visual" type="cylinder" fromto="0 0 -0.0975 0 0 0.0975" size="0.076" material="baxter_black"/>
            <geom class="baxter_visual" type="capsule" fromto="0.03 0 0 0.05 0 0" size="0.071" material="baxter_black"/>

            <body name="left_upper_elbow" pos="0.102 0 0" euler="1.5707963267948966 0 1.5707963267948966">
              <joint name="left_e0" class="baxter_elbow" range="-3.05418 3.05418" user="1.5 4"/>
              <inertial pos="-0.00276 0.00132 0.18086" mass="4.31272" fullinertia="0.02661734 0.02844355 0.01248008 0.00029271 0.0039219 0.00108389"/>
              <geom class="baxter_collision" type="capsule" fromto="-0.006 0 0.098 -0.006 0 0.20" size="0.086"/>
              <geom class="baxter_collision" type="capsule" fromto="0.069 -0.015 0.26242 0.069 0.015 0.26242" size="0.064"/>
              <geom class="baxter_visual" type="capsule" fromto="-0.006 0 0.098 -0.006 0 0.20" size="0.086" material="baxter_red"/>
              <geom class="baxter_visual" type="capsule" fromto="0.069 -0.015 0.26242 0.069 0.015 0.26242" size="0.064" material="baxter_red"/>

              <body name="left_lower_elbow" pos="0.069 0 0.26242" euler="-1.5707963267948966 -1.5707963267948966 0">
                <joint name="left_e1" class="baxter_elbow" range="-0.05 2.618" user="1.5 4"/>
                <inertial pos="0.02611 0.00159 -0.01117" mass="2.07206" fullinertia="0.00711583 0.01318228 0.00926852 0.00036036 0.00074595 -0.00019663"/>
                <geom class="baxter_collision" type="cylinder" fromto="0 0 -0.095 0 0 0.095" size="0.07"/>
                <geom class="baxter_collision" type="capsule" fromto="0 0 0 0.025 0 0" size="0.067"/>
                <geom class="baxter_visual" type="cylinder" fromto="0 0 -0.095 0 0 0.095" size="0.07" material="baxter_black"/>
                <geom class="baxter_visual" type="capsule" fromto="0 0 0 0.025 0 0" size="0.067" material="baxter_black"/>

                <body name="left_upper_forearm" pos="0.10359 0 0" euler="1.5707963267948966 0 1.5707963267948966">
                  <joint name="left_w0" class="baxter_wrist" range="-3.059 3.059" user="4 8"/>
                  <inertial pos="-0.00168 0.0046 0.13952" mass="2.24665" fullinertia="0.01667743 0.01675457 0.00374631 0.00018404 0.00018658 -0.00064732"/>
                  <geom class="baxter_collision" type="capsule" fromto="-0.007 0 0.061 -0.007 0 0.22" size="0.079"/>
                  <geom class="baxter_collision" type="capsule" fromto="0.01 -0.02 0.2707 0.01 0.02 0.2707" size="0.054"/>
                  <geom class="baxter_visual" type="capsule" fromto="-0.007 0 0.061 -0.007 0 0.22" size="0.079" material="baxter_red"/>
                  <geom class="baxter_visual" type="capsule" fromto="0.01 -0.02 0.2707 0.01 0.02 0.2707" size="0.054" material="baxter_red"/>

                  <body name="left_lower_forearm" pos="0.01 0 0.2707" euler="-1.5707963267948966 -1.5707963267948966 0">
                    <joint name="left_w1" class="baxter_wrist" range="-1.5708 2.094" user="4 8"/>
                    <inertial pos="0.06041 0.00697 0.006" mass="1.60979" fullinertia="0.00387607 0.00700538 0.00552755 -0.00044385 -0.00021115 0.00015348"/>
                    <geom class="baxter_collision" type="cylinder" fromto="0 0 -0.083 0 0 0.086" size="0.06"/>
                    <geom class="baxter_collision" type="capsule" fromto="0 0 0 0.106 0 0" size="0.062"/>
                    <geom class="baxter_visual" type="cylinder" fromto="0 0 -0.083 0 0 0.086" size="0.06" material="baxter_black"/>
                    <geom class="baxter_visual" type="capsule" fromto="0 0 0 0.106 0 0" size="0.062" material="baxter_black"/>

                    <body name="left_wrist" pos="0.115975 0 0" euler="1.5707963267948966 0 1.5707963267948966">
                      <joint name="left_w2" class="baxter_wrist" range="-3.059 3.059" user="4 8"/>
                      <inertial pos="0.00198 0.00125 0.01855" mass="0.35093" fullinertia="0.00025289 0.00026886 0.00030741 5.7531e-06 -1.5935e-06 -5.1982e-06"/>
                      <geom class="baxter_collision" type="cylinder" fromto="0 0 0.054 0 0 0.11355" size="0.0565"/>
                      <geom class="baxter_visual" type="cylinder" fromto="0 0 0.054 0 0 0.105" size="0.0565" material="baxter_dark"/>
                      <geom class="baxter_visual" type="cylinder" fromto="0 0 0.105 0 0 0.11355" size="0.045" material="baxter_grey"/>

                      <body name="left_hand" pos="0 0 0.11355">
                        <inertial pos="0.01093 0.00042 -0.01532" mass="0.19125" fullinertia="0.00017588 0.00021166 0.00023745 1.4707e-06 2.43633e-05 1.7269e-06"/>
                        <site name="left_flange" size="0.01" rgba="0 0 1 1" group="4"/>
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
    <!-- The torso and the mounts are welded to the world, so MuJoCo's parent filter does not
         cover their children: the upper shoulder turns on its collar inside the torso. -->
    <exclude body1="baxter_torso" body2="right_upper_shoulder"/>
    <exclude body1="right_arm_mount" body2="right_upper_shoulder"/>
    <exclude body1="baxter_torso" body2="left_upper_shoulder"/>
    <exclude body1="left_arm_mount" body2="left_upper_shoulder"/>
  </contact>

  <actuator>
    <position name="right_s0_pos" joint="right_s0" kp="3000" ctrlrange="-1.70168 1.70168" forcerange="-50 50"/>
    <position name="right_s1_pos" joint="right_s1" kp="8000" ctrlrange="-2.147 1.047" forcerange="-100 100"/>
    <position name="right_e0_pos" joint="right_e0" kp="3000" ctrlrange="-3.05418 3.05418" forcerange="-50 50"/>
    <position name="right_e1_pos" joint="right_e1" kp="3000" ctrlrange="-0.05 2.618" forcerange="-50 50"/>
    <position name="right_w0_pos" joint="right_w0" kp="500" ctrlrange="-3.059 3.059" forcerange="-15 15"/>
    <position name="right_w1_pos" joint="right_w1" kp="500" ctrlrange="-1.5708 2.094" forcerange="-15 15"/>
    <position name="right_w2_pos" joint="right_w2" kp="300" ctrlrange="-3.059 3.059" forcerange="-15 15"/>
    <position name="left_s0_pos" joint="left_s0" kp="3000" ctrlrange="-1.70168 1.70168" forcerange="-50 50"/>
    <position name="left_s1_pos" joint="left_s1" kp="8000" ctrlrange="-2.147 1.047" forcerange="-100 100"/>
    <position name="left_e0_pos" joint="left_e0" kp="3000" ctrlrange="-3.05418 3.05418" forcerange="-50 50"/>
    <position name="left_e1_pos" joint="left_e1" kp="3000" ctrlrange="-0.05 2.618" forcerange="-50 50"/>
    <position name="left_w0_pos" joint="left_w0" kp="500" ctrlrange="-3.059 3.059" forcerange="-15 15"/>
    <position name="left_w1_pos" joint="left_w1" kp="500" ctrlrange="-1.5708 2.094" forcerange="-15 15"/>
    <position name="left_w2_pos" joint="left_w2" kp="300" ctrlrange="-3.059 3.059" forcerange="-15 15"/>
    <velocity name="right_s0_vel" joint="right_s0" kv="100" ctrlrange="-1.5 1.5" forcerange="-50 50"/>
    <velocity name="right_s1_vel" joint="right_s1" kv="200" ctrlrange="-1.5 1.5" forcerange="-100 100"/>
    <velocity name="right_e0_vel" joint="right_e0" kv="60" ctrlrange="-1.5 1.5" forcerange="-50 50"/>
    <velocity name="right_e1_vel" joint="right_e1" kv="60" ctrlrange="-1.5 1.5" forcerange="-50 50"/>
    <velocity name="right_w0_vel" joint="right_w0" kv="10" ctrlrange="-4 4" forcerange="-15 15"/>
    <velocity name="right_w1_vel" joint="right_w1" kv="10" ctrlrange="-4 4" forcerange="-15 15"/>
    <velocity name="right_w2_vel" joint="right_w2" kv="6" ctrlrange="-4 4" forcerange="-15 15"/>
    <velocity name="left_s0_vel" joint="left_s0" kv="100" ctrlrange="-1.5 1.5" forcerange="-50 50"/>
    <velocity name="left_s1_vel" joint="left_s1" kv="200" ctrlrange="-1.5 1.5" forcerange="-100 100"/>
    <velocity name="left_e0_vel" joint="left_e0" kv="60" ctrlrange="-1.5 1.5" forcerange="-50 50"/>
    <velocity name="left_e1_vel" joint="left_e1" kv="60" ctrlrange="-1.5 1.5" forcerange="-50 50"/>
    <velocity name="left_w0_vel" joint="left_w0" kv="10" ctrlrange="-4 4" forcerange="-15 15"/>
    <velocity name="left_w1_vel" joint="left_w1" kv="10" ctrlrange="-4 4" forcerange="-15 15"/>
    <velocity name="left_w2_vel" joint="left_w2" kv="6" ctrlrange="-4 4" forcerange="-15 15"/>
  </actuator>

  <custom>
    <!-- The base (torso) frame sits 0.93 m above the floor (Gazebo spawn height). -->
    <numeric name="jist_floor_height" data="-0.93"/>
  </custom>

  <keyframe>
    <!-- The published "untuck" pose (baxter_tools tuck_arms.py): right arm, then left arm,
         joint order s0 s1 e0 e1 w0 w1 w2. -->
    <key name="home" qpos="0.08 -1.0 1.19 1.94 -0.67 1.03 0.50  -0.08 -1.0 -1.19 1.94 0.67 1.03 -0.50"/>
  </keyframe>
</mujoco>
