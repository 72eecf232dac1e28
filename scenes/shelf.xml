<!--
  Shelf: a storage shelf of 3 x 3 bins, each 0.30 m wide, 0.30 m high and 0.40 m deep, the
  bottom row at 0.60 m. Its open front faces -x at x = 0.
  Static geometry of the "shelf" scene (scene description: shelf.json).
-->
<mujoco model="shelf">
  <compiler angle="radian" eulerseq="XYZ" autolimits="true"/>
  <default>
    <default class="shelf">
      <geom type="box" group="2" contype="1" conaffinity="1" friction="0.8 0.005 0.0001" material="shelf_board"/>
    </default>
  </default>
  <asset>
    <texture name="scene_floor" type="2d" builtin="checker" rgb1="0.32 0.34 0.36" rgb2="0.27 0.29 0.31" width="512" height="512"/>
    <material name="scene_floor" texture="scene_floor" texrepeat="10 10" reflectance="0.05"/>
    <texture name="scene_sky" type="skybox" builtin="gradient" rgb1="0.6 0.68 0.78" rgb2="0.12 0.12 0.14" width="256" height="256"/>
    <material name="shelf_board" rgba="0.78 0.72 0.62 1" specular="0.15"/>
    <!-- The side walls are see-through in renders so a camera beside the shelf sees into the
         bins; collisions do not care about colour. -->
    <material name="shelf_wall" rgba="0.78 0.72 0.62 0.3" specular="0.15"/>
    <material name="shelf_cabinet" rgba="0.45 0.42 0.38 1" specular="0.15"/>
  </asset>
  <worldbody>
    <light name="scene_light" pos="-1.5 -1.0 3.0" dir="0.5 0.3 -1" directional="true" diffuse="0.55 0.55 0.55" castshadow="true"/>
    <geom name="floor" type="plane" size="0 0 0.05" material="scene_floor" contype="1" conaffinity="1"/>
    <body name="shelf" childclass="shelf">
      <!-- Cabinet below the bins, boards (tops at 0.60, 0.92, 1.24; roof at 1.56). -->
      <geom name="shelf_cabinet" pos="0.21 0 0.29" size="0.21 0.49 0.29" material="shelf_cabinet"/>
      <geom name="shelf_board_0" pos="0.21 0 0.59" size="0.21 0.49 0.01"/>
      <geom name="shelf_board_1" pos="0.21 0 0.91" size="0.21 0.49 0.01"/>
      <geom name="shelf_board_2" pos="0.21 0 1.23" size="0.21 0.49 0.01"/>
      <geom name="shelf_roof" pos="0.21 0 1.55" size="0.21 0.49 0.01"/>
      <!-- Walls between the columns (bins at y = -0.32, 0, 0.32) and the back. -->
      <geom name="shelf_wall_left" pos="0.21 0.48 1.07" size="0.21 0.01 0.47" material="shelf_wall"/>
      <geom name="shelf_wall_inner_left" pos="0.21 0.16 1.07" size="0.21 0.01 0.47" material="shelf_wall"/>
      <geom name="shelf_wall_inner_right" pos="0.21 -0.16 1.07" size="0.21 0.01 0.47" material="shelf_wall"/>
      <geom name="shelf_wall_right" pos="0.21 -0.48 1.07" size="0.21 0.01 0.47" material="shelf_wall"/>
      <geom name="shelf_back" pos="0.41 0 1.07" size="0.01 0.49 0.47"/>
    </body>
  </worldbody>
</mujoco>
