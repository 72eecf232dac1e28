<!--
  Table: a 0.8 x 1.2 m table top 0.75 m above the floor, on four legs.
  Static geometry of the "table" scene (scene description: table.json).
-->
<mujoco model="table">
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>
  <default>
    <default class="table">
      <geom group="2" contype="1" conaffinity="1" friction="0.8 0.005 0.0001"/>
    </default>
  </default>
  <asset>
    <texture name="scene_floor" type="2d" builtin="checker" rgb1="0.32 0.34 0.36" rgb2="0.27 0.29 0.31" width="512" height="512"/>
    <material name="scene_floor" texture="scene_floor" texrepeat="10 10" reflectance="0.05"/>
    <texture name="scene_sky" type="skybox" builtin="gradient" rgb1="0.6 0.68 0.78" rgb2="0.12 0.12 0.14" width="256" height="256"/>
    <material name="table_wood" rgba="0.62 0.47 0.32 1" specular="0.2"/>
    <material name="table_leg" rgba="0.25 0.25 0.27 1" specular="0.3"/>
  </asset>
  <worldbody>
    <light name="scene_light" pos="0.5 -1.5 3.0" dir="-0.2 0.4 -1" directional="true" diffuse="0.55 0.55 0.55" castshadow="true"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="scene_floor" contype="1" conaffinity="1"/>
    <body name="table" childclass="table">
      <geom name="table_top" type="box" pos="0 0 0.73" size="0.4 0.6 0.02" material="table_wood"/>
      <geom name="table_leg_0" type="box" pos="0.35 0.55 0.355" size="0.025 0.025 0.355" material="table_leg"/>
      <geom name="table_leg_1" type="box" pos="-0.35 0.55 0.355" size="0.025 0.025 0.355" material="table_leg"/>
      <geom name="table_leg_2" type="box" pos="0.35 -0.55 0.355" size="0.025 0.025 0.355" material="table_leg"/>
      <geom name="table_leg_3" type="box" pos="-0.35 -0.55 0.355" size="0.025 0.025 0.355" material="table_leg"/>
    </body>
  </worldbody>
</mujoco>
