<!--
  Parallel-jaw gripper: the Rethink electric gripper for Baxter, two coupled fingers.
  Dimensions from the published Baxter gripper description (rethink_ee_description): gripper
  base 25 mm above the hand flange, base housing about 58 mm across and 100 mm along the jaw
  axis; fingers on prismatic joints along y, 20.833 mm travel each (41.7 mm stroke); extended
  narrow fingers 112.7 mm long with half-round tips (r 8 mm, 37 mm long); fingers in slot 3,
  9.5 mm per slot per finger, which gives a 25.5 mm closed and 67 mm open gap.
  Masses are the published placeholders (base 0.3 kg, fingers 0.03 kg with tips).

  A single motor drives both fingers through a mimic coupling (an equality constraint); its
  force limit, 40 N, gives the published 20 N per finger. Closing to joint value 0 squeezes.
  Tool centre point: the middle of the finger pads, 142.7 mm from the flange (the published
  endpoint, 157.7 mm, is the fingertip end).

  The collision geoms' contacts are stiff (solref 5 ms, as Menagerie's Robotiq 2F-85 pads
  have): MuJoCo's friction is soft, and on the default 20 ms an object held by the jaws creeps
  along them, out of the hand over a long transit.
-->
<mujoco model="parallel">
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>

  <default>
    <default class="parallel">
      <joint type="slide" axis="0 1 0" damping="20" armature="0.2"/>
      <geom friction="1.5 0.02 0.0005" condim="4"/>
      <default class="parallel_collision">
        <geom group="3" contype="1" conaffinity="1" rgba="0.8 0.2 0.2 0.4" solref="0.005 1"/>
      </default>
      <default class="parallel_visual">
        <geom group="2" contype="0" conaffinity="0" mass="0"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="parallel_housing" rgba="0.12 0.12 0.13 1" specular="0.3"/>
    <material name="parallel_finger" rgba="0.6 0.6 0.62 1" specular="0.5"/>
    <material name="parallel_tip" rgba="0.08 0.08 0.08 1" specular="0.1"/>
  </asset>

  <worldbody>
    <body name="parallel_base" childclass="parallel">
      <inertial pos="0 0 0.045" mass="0.3" diaginertia="0.0004 0.0002 0.0004"/>
      <!-- Housing: 58 mm across (x, z), 100 mm along the jaw axis (y), centred on the gripper
           base frame 25 mm above the flange. -->
      <geom name="parallel_housing" class="parallel_collision" type="box" pos="0 0 0.0265" size="0.029 0.05 0.0265"/>
      <geom class="parallel_visual" type="box" pos="0 0 0.0265" size="0.029 0.05 0.0265" material="parallel_housing"/>
      <site name="tcp" pos="0 0 0.1427" size="0.005" rgba="1 0 0 1" group="4"/>
      <!-- Convex hull of the open gripper for the DISP metric. -->
      <site name="hull_0" pos="0.029 0.055 0" size="0.002" group="5"/>
      <site name="hull_1" pos="-0.029 0.055 0" size="0.002" group="5"/>
      <site name="hull_2" pos="0.029 -0.055 0" size="0.002" group="5"/>
      <site name="hull_3" pos="-0.029 -0.055 0" size="0.002" group="5"/>
      <site name="hull_4" pos="0.029 0.055 0.163" size="0.002" group="5"/>
      <site name="hull_5" pos="-0.029 0.055 0.163" size="0.002" group="5"/>
      <site name="hull_6" pos="0.029 -0.055 0.163" size="0.002" group="5"/>
      <site name="hull_7" pos="-0.029 -0.055 0.163" size="0.002" group="5"/>

      <!-- Finger frames at the gripper base + (0, +-8 mm slot offset, 20 mm). Joint value 0 is
           closed; +-0.020833 is open. -->
      <body name="parallel_finger_left" pos="0 0.008 0.045">
        <joint name="parallel_left" range="0 0.020833"/>
        <inertial pos="0 0.017 0.06" mass="0.03" diaginertia="3e-5 3e-5 2e-6"/>
        <geom name="parallel_finger_left" class="parallel_collision" type="box" pos="0 0.01725 0.0615" size="0.005 0.00675 0.05635"/>
        <geom name="parallel_tip_left" class="parallel_collision" type="cylinder" pos="0 0.01275 0.0977" size="0.008 0.0185" friction="1.8 0.02 0.0005"/>
        <geom class="parallel_visual" type="box" pos="0 0.01725 0.0615" size="0.005 0.00675 0.05635" material="parallel_finger"/>
        <geom class="parallel_visual" type="cylinder" pos="0 0.01275 0.0977" size="0.008 0.0185" material="parallel_tip"/>
      </body>
      <body name="parallel_finger_right" pos="0 -0.008 0.045">
        <joint name="parallel_right" range="-0.020833 0"/>
        <inertial pos="0 -0.017 0.06" mass="0.03" diaginertia="3e-5 3e-5 2e-6"/>
        <geom name="parallel_finger_right" class="parallel_collision" type="box" pos="0 -0.01725 0.0615" size="0.005 0.00675 0.05635"/>
        <geom name="parallel_tip_right" class="parallel_collision" type="cylinder" pos="0 -0.01275 0.0977" size="0.008 0.0185" friction="1.8 0.02 0.0005"/>
        <geom class="parallel_visual" type="box" pos="0 -0.01725 0.0615" size="0.005 0.00675 0.05635" material="parallel_finger"/>
        <geom class="parallel_visual" type="cylinder" pos="0 -0.01275 0.0977" size="0.008 0.0185" material="parallel_tip"/>
      </body>
    </body>
  </worldbody>

  <equality>
    <joint name="parallel_mimic" joint1="parallel_right" joint2="parallel_left" polycoef="0 -1 0 0 0"/>
  </equality>

  <actuator>
    <position name="parallel_jaw" joint="parallel_left" kp="4000" ctrlrange="0 0.020833" forcerange="-40 40"/>
  </actuator>

  <keyframe>
    <key name="open" qpos="0.020833 -0.020833" ctrl="0.020833"/>
    <key name="closed" qpos="0 0" ctrl="0"/>
  </keyframe>
</mujoco>
