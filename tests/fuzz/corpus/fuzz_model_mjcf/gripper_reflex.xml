<!--
  RightHand Robotics ReFlex hand: three underactuated fingers, two with coupled preshape.
  Geometry from the published ReFlex description (reflex-ros-pkg): palm 138 x 106 x 93 mm with
  its origin on the mounting face; swivels of fingers 1 and 2 at (0.0504, +-0.026, 0.063);
  their proximal axles 10 mm out and 18.6 mm up from the swivel; the thumb's axle at
  (-0.03, 0, 0.0816) turned pi about z; proximal segment 76 mm to the distal frame (60 mm link
  plus a 16 mm flexure), distal segment 45.5 mm; fingers 14 mm wide, 22 mm (proximal) and
  17.5 mm (distal) thick.

  This project's conventions (the published description has no joint limits and an unclear
  zero): a finger at flexion 0 points straight up, along the approach direction (+z), which is
  "open" (a 68 mm gap between fingers and thumb); positive flexion curls it toward the palm
  centre; down to -0.35 splays it wider. Preshape 0 puts fingers 1 and 2
  side by side opposite the thumb (power grasp); preshape pi/2 turns them to face each other
  (pinch). Flexion is driven through a tendon over the proximal and distal joints, with a stiffer
  spring on the distal one, so a finger closes at the base first and its tip wraps after the
  proximal link touches: the real hand's underactuation. The flexure is drawn as a dark block. Masses, springs and motor strength are
  estimates (none are published). The palm-to-flange adapter is not published and not modelled.
  Tool centre point: between the fingers and the thumb, 150 mm above the mounting face.
-->
<mujoco model="reflex">
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>

  <default>
    <default class="reflex">
      <joint damping="0.05" armature="0.002"/>
      <geom friction="1.2 0.01 0.0005" condim="4"/>
      <default class="reflex_collision">
        <geom group="3" contype="1" conaffinity="1" rgba="0.8 0.2 0.2 0.4"/>
      </default>
      <default class="reflex_visual">
        <geom group="2" contype="0" conaffinity="0" mass="0"/>
      </default>
      <default class="reflex_flex">
        <joint axis="0 -1 0" range="-0.35 1.0" stiffness="0.02" springref="0"/>
      </default>
      <default class="reflex_distal">
        <joint axis="0 -1 0" range="0 1.3" stiffness="0.06" springref="0"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="reflex_palm" rgba="0.18 0.18 0.19 1" specular="0.3"/>
    <material name="reflex_finger" rgba="0.85 0.85 0.82 1" specular="0.3"/>
    <material name="reflex_pad" rgba="0.35 0.5 0.75 1" specular="0.1"/>
  </asset>

  <worldbody>
    <body name="reflex_palm" childclass="reflex">
      <inertial pos="0.014 0 0.045" mass="0.55" diaginertia="0.0012 0.0014 0.0015"/>
      <!-- Palm housing up to 63 mm, and the pad between the fingers up to 80 mm (published
           89.6 mm: lowered so curling fingers clear it, the real palm has notches there). -->
      <geom name="reflex_palm_box" class="reflex_collision" type="box" pos="0.014 0 0.0315" size="0.069 0.053 0.0315"/>
      <geom name="reflex_palm_pad" class="reflex_collision" type="box" pos="0.0115 0 0.0715" size="0.0235 0.04 0.0085"/>
      <geom class="reflex_visual" type="box" pos="0.014 0 0.0315" size="0.069 0.053 0.0315" material="reflex_palm"/>
      <geom class="reflex_visual" type="box" pos="0.0115 0 0.0715" size="0.0235 0.04 0.0085" material="reflex_pad"/>
      <site name="tcp" pos="0.015 0 0.15" size="0.005" rgba="1 0 0 1" group="4"/>
      <!-- Convex hull of the open hand (fingers straight up) for the DISP metric. -->
      <site name="hull_0" pos="0.084 0.053 0" size="0.002" group="5"/>
      <site name="hull_1" pos="-0.056 0.053 0" size="0.002" group="5"/>
      <site name="hull_2" pos="0.084 -0.053 0" size="0.002" group="5"/>
      <site name="hull_3" pos="-0.056 -0.053 0" size="0.002" group="5"/>
      <site name="hull_4" pos="0.084 0.053 0.205" size="0.002" group="5"/>
      <site name="hull_5" pos="-0.056 0.053 0.205" size="0.002" group="5"/>
      <site name="hull_6" pos="0.084 -0.053 0.205" size="0.002" group="5"/>
      <site name="hull_7" pos="-0.056 -0.053 0.205" size="0.002" group="5"/>

      <!-- Finger 1: swivel turns about +z, mirrored by finger 2 about -z. -->
      <body name="reflex_swivel_1" pos="0.0504 0.026 0.063">
        <joint name="reflex_preshape_1" axis="0 0 1" range="0 1.6"/>
        <inertial pos="0.005 0 0.01" mass="0.02" diaginertia="3e-6 3e-6 3e-6"/>
        <geom class="reflex_visual" type="cylinder" pos="0.005 0 0.0185" size="0.018 0.012" material="reflex_palm"/>
        <body name="reflex_proximal_1" pos="0.01 0 0.0186">
          <joint name="reflex_flex_1" class="reflex_flex"/>
          <inertial pos="0 0 0.035" mass="0.03" diaginertia="1.5e-5 1.5e-5 2e-6"/>
          <geom name="reflex_proximal_1" class="reflex_collision" type="box" pos="0 0 0.036" size="0.011 0.007 0.024"/>
          <geom class="reflex_visual" type="box" pos="0 0 0.036" size="0.011 0.007 0.024" material="reflex_finger"/>
          <geom class="reflex_visual" type="box" pos="-0.0115 0 0.038" size="0.001 0.0065 0.02" material="reflex_pad"/>
          <geom class="reflex_visual" type="box" pos="-0.0025 0 0.064" size="0.005 0.006 0.0045" material="reflex_palm"/>
          <body name="reflex_distal_1" pos="-0.0025 0 0.068">
            <joint name="reflex_distal_1" class="reflex_distal"/>
            <inertial pos="0 0 0.025" mass="0.015" diaginertia="4e-6 4e-6 1e-6"/>
            <geom name="reflex_distal_1" class="reflex_collision" type="box" pos="0 0 0.02675" size="0.00875 0.007 0.02675"/>
            <geom class="reflex_visual" type="box" pos="0 0 0.02675" size="0.00875 0.007 0.02675" material="reflex_finger"/>
            <geom class="reflex_visual" type="box" pos="-0.009 0 0.03" size="0.001 0.0065 0.016" material="reflex_pad"/>
          </body>
        </body>
      </body>

      <body name="reflex_swivel_2" pos="0.0504 -0.026 0.063">
        <joint name="reflex_preshape_2" axis="0 0 -1" range="0 1.6"/>
        <inertial pos="0.005 0 0.01" mass="0.02" diaginertia="3e-6 3e-6 3e-6"/>
        <geom class="reflex_visual" type="cylinder" pos="0.005 0 0.0185" size="0.018 0.012" material="reflex_palm"/>
        <body name="reflex_proximal_2" pos="0.01 0 0.0186">
          <joint name="reflex_flex_2" class="reflex_flex"/>
          <inertial pos="0 0 0.035" mass="0.03" diaginertia="1.5e-5 1.5e-5 2e-6"/>
          <geom name="reflex_proximal_2" class="reflex_collision" type="box" pos="0 0 0.036" size="0.011 0.007 0.024"/>
          <geom class="reflex_visual" type="box" pos="0 0 0.036" size="0.011 0.007 0.024" material="reflex_finger"/>
          <geom class="reflex_visual" type="box" pos="-0.0115 0 0.038" size="0.001 0.0065 0.02" material="reflex_pad"/>
          <geom class="reflex_visual" type="box" pos="-0.0025 0 0.064" size="0.005 0.006 0.0045" material="reflex_palm"/>
          <body name="reflex_distal_2" pos="-0.0025 0 0.068">
            <joint name="reflex_distal_2" class="reflex_distal"/>
            <inertial pos="0 0 0.025" mass="0.015" diaginertia="4e-6 4e-6 1e-6"/>
            <geom name="reflex_distal_2" class="reflex_collision" type="box" pos="0 0 0.02675" size="0.00875 0.007 0.02675"/>
            <geom class="reflex_visual" type="box" pos="0 0 0.02675" size="0.00875 0.007 0.02675" material="reflex_finger"/>
            <geom class="reflex_visual" type="box" pos="-0.009 0 0.03" size="0.001 0.0065 0.016" material="reflex_pad"/>
          </body>
        </body>
      </body>

      <!-- Finger 3, the thumb: no swivel; turned pi about z so it curls toward +x. -->
      <body name="reflex_proximal_3" pos="-0.03 0 0.0816" euler="0 0 3.141592653589793">
        <joint name="reflex_flex_3" class="reflex_flex"/>
        <inertial pos="0 0 0.035" mass="0.03" diaginertia="1.5e-5 1.5e-5 2e-6"/>
        <geom name="reflex_proximal_3" class="reflex_collision" type="box" pos="0 0 0.036" size="0.011 0.007 0.024"/>
        <geom class="reflex_visual" type="box" pos="0 0 0.036" size="0.011 0.007 0.024" material="reflex_finger"/>
        <geom class="reflex_visual" type="box" pos="-0.0115 0 0.038" size="0.001 0.0065 0.02" material="reflex_pad"/>
        <geom class="reflex_visual" type="box" pos="-0.0025 0 0.064" size="0.005 0.006 0.0045" material="reflex_palm"/>
        <body name="reflex_distal_3" pos="-0.0025 0 0.068">
          <joint name="reflex_distal_3" class="reflex_distal"/>
          <inertial pos="0 0 0.025" mass="0.015" diaginertia="4e-6 4e-6 1e-6"/>
          <geom name="reflex_distal_3" class="reflex_collision" type="box" pos="0 0 0.02675" size="0.00875 0.007 0.02675"/>
          <geom class="reflex_visual" type="box" pos="0 0 0.02675" size="0.00875 0.007 0.02675" material="reflex_finger"/>
          <geom class="reflex_visual" type="box" pos="-0.009 0 0.03" size="0.001 0.0065 0.016" material="reflex_pad"/>
        </body>
      </body>
    </body>
  </worldbody>

  <tendon>
    <!-- One motor per finger pulls a tendon over both joints. -->
    <fixed name="reflex_tendon_1"><joint joint="reflex_flex_1" coef="1"/><joint joint="reflex_distal_1" coef="1"/></fixed>
    <fixed name="reflex_tendon_2"><joint joint="reflex_flex_2" coef="1"/><joint joint="reflex_distal_2" coef="1"/></fixed>
    <fixed name="reflex_tendon_3"><joint joint="reflex_flex_3" coef="1"/><joint joint="reflex_distal_3" coef="1"/></fixed>
  </tendon>

  <equality>
    <!-- The preshape motor turns both swivels together, in opposite senses (mirrored axes). -->
    <joint name="reflex_preshape_coupling" joint1="reflex_preshape_2" joint2="reflex_preshape_1" polycoef="0 1 0 0 0"/>
  </equality>

  <actuator>
    <position name="reflex_finger_1" tendon="reflex_tendon_1" kp="3" ctrlrange="-0.35 2.3" forcerange="-0.8 0.8"/>
    <position name="reflex_finger_2" tendon="reflex_tendon_2" kp="3" ctrlrange="-0.35 2.3" forcerange="-0.8 0.8"/>
    <position name="reflex_finger_3" tendon="reflex_tendon_3" kp="3" ctrlrange="-0.35 2.3" forcerange="-0.8 0.8"/>
    <position name="reflex_preshape" joint="reflex_preshape_1" kp="10" ctrlrange="0 1.6" forcerange="-2 2"/>
  </actuator>

  <keyframe>
    <!-- qpos: preshape_1, flex_1, distal_1, preshape_2, flex_2, distal_2, flex_3, distal_3 -->
    <key name="open" qpos="0 0 0 0 0 0 0 0" ctrl="0 0 0 0"/>
    <key name="closed" qpos="0 1.0 1.3 0 1.0 1.3 1.0 1.3" ctrl="2.3 2.3 2.3 0"/>
  </keyframe>
</mujoco>
