// A one-axis robot for end-effector tests: a vertical slide carrying a flange, composed like a
// user's robot, so a test isolates the end effector from any arm.
#pragma once

#include <string>

namespace jist::testing {

/// MJCF of the gantry: its carriage starts `height` (m) above the floor and slides within
/// `range` ("lo hi", m) under a stiff position actuator "gantry_z_pos"; the flange site is
/// turned by `flange_euler` (XYZ, rad) from the world frame.
inline std::string GantryMjcf(double height, const std::string& range,
                              const std::string& flange_euler) {
  return R"(<mujoco model="gantry">
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>
  <size nuser_jnt="2"/>
  <default><default class="gantry"><joint damping="600" armature="1"/></default></default>
  <worldbody>
    <body name="gantry_carriage" pos="0 0 )" +
         std::to_string(height) + R"(" childclass="gantry">
      <joint name="gantry_z" type="slide" axis="0 0 1" range=")" +
         range + R"(" user="0.5 2"/>
      <inertial pos="0 0 0" mass="2" diaginertia="0.01 0.01 0.01"/>
      <site name="arm_flange" euler=")" +
         flange_euler + R"("/>
    </body>
  </worldbody>
  <actuator>
    <position name="gantry_z_pos" joint="gantry_z" kp="20000" forcerange="-500 500"/>
  </actuator>
  <keyframe><key name="home" qpos="0"/></keyframe>
</mujoco>)";
}

}  // namespace jist::testing
