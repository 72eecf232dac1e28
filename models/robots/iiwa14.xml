<!--
  KUKA LBR iiwa 14 R820, 7 DOF.
  Written for this project from the public kinematic description (joint origins, axes, limits,
  inertials as published in Drake's iiwa14 URDF, the same as iiwa_stack and MuJoCo Menagerie).
  Frames follow the URDF: each body frame sits at its joint, every joint turns about local z.
  Body euler angles are the URDF rpy values (compiler eulerseq="XYZ": fixed axes X, Y, Z).

  Collision geometry: primitives fitted to the bounding boxes of the link collision meshes
  (within about 1 cm). Visual geometry: the same shapes, coloured, contype=conaffinity=0.

  Joint user data = [max velocity rad/s, max acceleration rad/s^2] (published values).
  Actuators: a position servo (kp) and a velocity servo (kv) per joint; forcerange = published
  effort limits. kp, kv and armature are this project's choices (estimates): chosen so the arm
  tracks a trajectory within 1 cm with the executor's gravity feed-forward, and stays within
  about 1.5 cm under gravity without it.

  Conventions for robot files (see models/README.md): one site <arm>_flange per arm, z out of
  the flange; a keyframe "home"; defaults only in named classes.
-->
<mujoco model="iiwa14">
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>
  <size nuser_jnt="2"/>

  <default>
    <default class="iiwa">
      <joint axis="0 0 1" damping="0.5" armature="0.1"/>
      <default class="iiwa_collision">
        <geom group="3" contype="1" conaffinity="1" rgba="0.8 0.2 0.2 0.4" friction="1 0.005 0.0001"/>
      </default>
      <default class="iiwa_visual">
        <geom group="2" contype="0" conaffinity="0" mass="0"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="iiwa_white" rgba="0.86 0.86 0.84 1" specular="0.4" shininess="0.4"/>
    <material name="iiwa_orange" rgba="1.0 0.42 0.0 1" specular="0.3" shininess="0.3"/>
    <material name="iiwa_black" rgba="0.12 0.12 0.12 1" specular="0.3"/>
    <material name="iiwa_grey" rgba="0.45 0.45 0.47 1" specular="0.3"/>
  </asset>

  <worldbody>
    <body name="iiwa_link_0" childclass="iiwa">
      <inertial pos="-0.1 0 0.07" mass="5.0" diaginertia="0.05 0.06 0.03"/>
      <geom class="iiwa_collision" type="cylinder" fromto="-0.01 0 0 -0.01 0 0.1575" size="0.125"/>
      <geom class="iiwa_visual" type="cylinder" fromto="-0.01 0 0 -0.01 0 0.14" size="0.12" material="iiwa_grey"/>
      <geom class="iiwa_visual" type="cylinder" fromto="0 0 0.14 0 0 0.1575" size="0.09" material="iiwa_black"/>

      <body name="iiwa_link_1" pos="0 0 0.1575">
        <joint name="iiwa_joint_1" range="-2.96706 2.96706" user="1.48353 8.57"/>
        <inertial pos="0 -0.03 0.12" mass="5.76" diaginertia="0.033 0.0333 0.0123"/>
        <geom class="iiwa_collision" type="capsule" fromto="0 0 0.075 0 0 0.2025" size="0.085"/>
        <geom class="iiwa_collision" type="sphere" pos="0 -0.03 0.2025" size="0.085"/>
        <geom class="iiwa_visual" type="capsule" fromto="0 0 0.08 0 0 0.2025" size="0.08" material="iiwa_white"/>
        <geom class="iiwa_visual" type="cylinder" fromto="0 -0.115 0.2025 0 0.08 0.2025" size="0.082" material="iiwa_orange"/>

        <body name="iiwa_link_2" pos="0 0 0.2025" euler="1.5707963267948966 0 3.141592653589793">
          <joint name="iiwa_joint_2" range="-2.0944 2.0944" user="1.48353 8.57"/>
          <inertial pos="0.0003 0.059 0.042" mass="6.35" diaginertia="0.0305 0.0304 0.011"/>
          <geom class="iiwa_collision" type="capsule" fromto="0 0 0.03 0 0.115 0.03" size="0.09"/>
          <geom class="iiwa_visual" type="capsule" fromto="0 0.02 0.03 0 0.115 0.03" size="0.085" material="iiwa_white"/>

          <body name="iiwa_link_3" pos="0 0.2045 0" euler="1.5707963267948966 0 3.141592653589793">
            <joint name="iiwa_joint_3" range="-2.96706 2.96706" user="1.74533 8.74"/>
            <inertial pos="0 0.03 0.13" mass="3.5" diaginertia="0.025 0.0238 0.0076"/>
            <geom class="iiwa_collision" type="capsule" fromto="0 0 0.06 0 0.04 0.215" size="0.07"/>
            <geom class="iiwa_visual" type="capsule" fromto="0 0 0.06 0 0.0 0.14" size="0.066" material="iiwa_white"/>
            <geom class="iiwa_visual" type="cylinder" fromto="0 -0.068 0.2155 0 0.1 0.2155" size="0.068" material="iiwa_orange"/>

            <body name="iiwa_link_4" pos="0 0 0.2155" euler="1.5707963267948966 0 0">
              <joint name="iiwa_joint_4" range="-2.0944 2.0944" user="1.309 11.36"/>
              <inertial pos="0 0.067 0.034" mass="3.5" diaginertia="0.017 0.0164 0.006"/>
              <geom class="iiwa_collision" type="capsule" fromto="0 0 0.025 0 0.105 0.025" size="0.08"/>
              <geom class="iiwa_visual" type="capsule" fromto="0 0.02 0.025 0 0.105 0.025" size="0.075" material="iiwa_white"/>

              <body name="iiwa_link_5" pos="0 0.1845 0" euler="-1.5707963267948966 3.141592653589793 0">
                <joint name="iiwa_joint_5" range="-2.96706 2.96706" user="2.26893 12.23"/>
                <inertial pos="0.0001 0.021 0.076" mass="3.5" diaginertia="0.01 0.0087 0.00449"/>
                <geom class="iiwa_collision" type="capsule" fromto="0 0 0.06 0 0.04 0.20" size="0.068"/>
                <geom class="iiwa_visual" type="capsule" fromto="0 0 0.06 0 0.0 0.13" size="0.064" material="iiwa_white"/>
                <geom class="iiwa_visual" type="cylinder" fromto="0 -0.066 0.2155 0 0.07 0.2155" size="0.066" material="iiwa_orange"/>

                <body name="iiwa_link_6" pos="0 0 0.2155" euler="1.5707963267948966 0 0">
                  <joint name="iiwa_joint_6" range="-2.0944 2.0944" user="2.35619 15.72"/>
                  <inertial pos="0 0.0006 0.0004" mass="1.8" diaginertia="0.0049 0.0047 0.0036"/>
                  <geom class="iiwa_collision" type="sphere" size="0.08"/>
                  <geom class="iiwa_visual" type="sphere" size="0.075" material="iiwa_white"/>

                  <body name="iiwa_link_7" pos="0 0.081 0" euler="-1.5707963267948966 3.141592653589793 0">
                    <joint name="iiwa_joint_7" range="-3.05433 3.05433" user="2.35619 15.72"/>
                    <inertial pos="0 0 0.02" mass="1.2" diaginertia="0.001 0.001 0.001"/>
                    <geom class="iiwa_collision" type="cylinder" fromto="0 0 -0.01 0 0 0.045" size="0.052"/>
                    <geom class="iiwa_visual" type="cylinder" fromto="0 0 -0.01 0 0 0.035" size="0.052" material="iiwa_grey"/>
                    <geom class="iiwa_visual" type="cylinder" fromto="0 0 0.035 0 0 0.045" size="0.04" material="iiwa_black"/>
                    <!-- The media flange: z out of the flange face. -->
                    <site name="arm_flange" pos="0 0 0.045" size="0.01" rgba="0 0 1 1" group="4"/>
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
    <!-- Adjacent links touch by construction; so do base and link 2 around joint 1's housing. -->
    <exclude body1="iiwa_link_0" body2="iiwa_link_2"/>
  </contact>

  <actuator>
    <position name="iiwa_joint_1_pos" joint="iiwa_joint_1" kp="6000" ctrlrange="-2.96706 2.96706" forcerange="-320 320"/>
    <position name="iiwa_joint_2_pos" joint="iiwa_joint_2" kp="6000" ctrlrange="-2.0944 2.0944" forcerange="-320 320"/>
    <position name="iiwa_joint_3_pos" joint="iiwa_joint_3" kp="3000" ctrlrange="-2.96706 2.96706" forcerange="-176 176"/>
    <position name="iiwa_joint_4_pos" joint="iiwa_joint_4" kp="3000" ctrlrange="-2.0944 2.0944" forcerange="-176 176"/>
    <position name="iiwa_joint_5_pos" joint="iiwa_joint_5" kp="1500" ctrlrange="-2.96706 2.96706" forcerange="-110 110"/>
    <position name="iiwa_joint_6_pos" joint="iiwa_joint_6" kp="1000" ctrlrange="-2.0944 2.0944" forcerange="-40 40"/>
    <position name="iiwa_joint_7_pos" joint="iiwa_joint_7" kp="500" ctrlrange="-3.05433 3.05433" forcerange="-40 40"/>
    <velocity name="iiwa_joint_1_vel" joint="iiwa_joint_1" kv="300" ctrlrange="-1.48353 1.48353" forcerange="-320 320"/>
    <velocity name="iiwa_joint_2_vel" joint="iiwa_joint_2" kv="300" ctrlrange="-1.48353 1.48353" forcerange="-320 320"/>
    <velocity name="iiwa_joint_3_vel" joint="iiwa_joint_3" kv="100" ctrlrange="-1.74533 1.74533" forcerange="-176 176"/>
    <velocity name="iiwa_joint_4_vel" joint="iiwa_joint_4" kv="100" ctrlrange="-1.309 1.309" forcerange="-176 176"/>
    <velocity name="iiwa_joint_5_vel" joint="iiwa_joint_5" kv="40" ctrlrange="-2.26893 2.26893" forcerange="-110 110"/>
    <velocity name="iiwa_joint_6_vel" joint="iiwa_joint_6" kv="25" ctrlrange="-2.35619 2.35619" forcerange="-40 40"/>
    <velocity name="iiwa_joint_7_vel" joint="iiwa_joint_7" kv="15" ctrlrange="-2.35619 2.35619" forcerange="-40 40"/>
  </actuator>

  <keyframe>
    <!-- Untucked: shoulder forward, elbow bent, flange pointing forward and down. -->
    <key name="home" qpos="0 0 0 -1.6 0 0.6 0"/>
  </keyframe>
</mujoco>
