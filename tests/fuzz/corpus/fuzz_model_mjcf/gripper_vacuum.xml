<!--
  Vacuum suction cup (single cup), after the Rethink pneumatic gripper for Baxter.
  Dimensions from the published description: base block 62 x 75 mm, about 45 mm tall; stem
  diameter 24 mm from 43 to 71 mm; cup lip diameter 34 mm from 71 to 77.5 mm; tool centre point
  80 mm from the mounting face. Masses are estimates (the published value is a placeholder).

  Suction is an adhesion actuator on the cup body: MuJoCo applies it through contacts, so the
  cup geom detects contacts 6 mm out (gap, beyond its zero margin) and attracts a surface just
  before touching; such a contact exerts no force of its own until the surfaces touch.
  The cup rides on a short, stiff, damped slide (its bellows) so contact stays gentle. The lip's
  contact is stiff (its own solref, by priority): with the objects' default mix the 30 N
  adhesion sank a light box 5 mm into the lip and bounced it. Once a body rests on the lip the
  executor's seal welds it to the cup (src/sim/suction_seal.h).
  Frame: the root body is the mounting (flange) frame; z points out of the tool.
-->
<mujoco model="vacuum">
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>

  <default>
    <default class="vacuum">
      <geom friction="1.2 0.01 0.0001"/>
      <default class="vacuum_collision">
        <geom group="3" contype="1" conaffinity="1" rgba="0.8 0.2 0.2 0.4"/>
      </default>
      <default class="vacuum_visual">
        <geom group="2" contype="0" conaffinity="0" mass="0"/>
      </default>
    </default>
  </default>

  <asset>
    <material name="vacuum_body" rgba="0.15 0.15 0.16 1" specular="0.3"/>
    <material name="vacuum_stem" rgba="0.7 0.7 0.72 1" specular="0.6"/>
    <material name="vacuum_cup" rgba="0.2 0.35 0.75 1" specular="0.2"/>
  </asset>

  <worldbody>
    <body name="vacuum_base" childclass="vacuum">
      <inertial pos="0 0 0.03" mass="0.3" diaginertia="0.0003 0.0003 0.0002"/>
      <geom class="vacuum_collision" type="box" pos="0 0 0.0225" size="0.031 0.0375 0.0225"/>
      <geom class="vacuum_collision" type="cylinder" fromto="0 0 0.045 0 0 0.071" size="0.012"/>
      <geom class="vacuum_visual" type="box" pos="0 0 0.0225" size="0.031 0.0375 0.0225" material="vacuum_body"/>
      <geom class="vacuum_visual" type="cylinder" fromto="0 0 0.045 0 0 0.071" size="0.012" material="vacuum_stem"/>
      <site name="tcp" pos="0 0 0.08" size="0.005" rgba="1 0 0 1" group="4"/>
      <!-- Convex hull of the tool (for the DISP metric): the base block and the cup lip. -->
      <site name="hull_0" pos="0.031 0.0375 0" size="0.002" group="5"/>
      <site name="hull_1" pos="-0.031 0.0375 0" size="0.002" group="5"/>
      <site name="hull_2" pos="0.031 -0.0375 0" size="0.002" group="5"/>
      <site name="hull_3" pos="-0.031 -0.0375 0" size="0.002" group="5"/>
      <site name="hull_4" pos="0.017 0 0.0775" size="0.002" group="5"/>
      <site name="hull_5" pos="-0.017 0 0.0775" size="0.002" group="5"/>
      <site name="hull_6" pos="0 0.017 0.0775" size="0.002" group="5"/>
      <site name="hull_7" pos="0 -0.017 0.0775" size="0.002" group="5"/>
      <body name="vacuum_cup" pos="0 0 0.071">
        <joint name="vacuum_bellows" type="slide" axis="0 0 1" range="-0.004 0" stiffness="400" damping="20" armature="0.01"/>
        <inertial pos="0 0 0.003" mass="0.02" diaginertia="2e-6 2e-6 2e-6"/>
        <geom name="vacuum_cup_lip" class="vacuum_collision" type="cylinder" pos="0 0 0.00325" size="0.017 0.00325" margin="0" gap="0.006" priority="1" solref="0.004 1" solimp="0.95 0.99 0.001"/>
        <geom class="vacuum_visual" type="cylinder" pos="0 0 0.00325" size="0.017 0.00325" material="vacuum_cup"/>
      </body>
    </body>
  </worldbody>

  <actuator>
    <adhesion name="vacuum_suction" body="vacuum_cup" ctrlrange="0 1" gain="30"/>
  </actuator>

  <keyframe>
    <key name="open" qpos="0" ctrl="0"/>
    <key name="closed" qpos="0" ctrl="1"/>
  </keyframe>
</mujoco>
