<?xml version="1.0"?>
<robot name="testarm">
  <material name="blue"><color rgba="0.1 0.2 0.8 1"/></material>
  <link name="base">
    <inertial><origin xyz="0 0 0.05"/><mass value="3"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.08" length="0.1"/></geometry></collision>
    <visual><origin xyz="0 0 0.05"/><geometry><cylinder radius="0.08" length="0.1"/></geometry>
      <material name="blue"/></visual>
  </link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0.4"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="100" velocity="1.5"/>
    <dynamics damping="0.5"/>
  </joint>
  <link name="l1">
    <inertial><origin xyz="0.01 0.02 0.15" rpy="0.3 -0.2 0.7"/><mass value="2"/>
      <inertia ixx="0.03" ixy="0.001" ixz="-0.002" iyy="0.025" iyz="0.003" izz="0.01"/></inertial>
    <collision><origin xyz="0 0 0.15" rpy="0.1 0.2 0.3"/><geometry><box size="0.1 0.12 0.3"/></geometry></collision>
    <visual><origin xyz="0 0 0.15" rpy="0.1 0.2 0.3"/><geometry><box size="0.1 0.12 0.3"/></geometry>
      <material name="orange"><color rgba="1 0.5 0 1"/></material></visual>
  </link>
  <joint name="j2" type="prismatic">
    <parent link="l1"/><child link="l2"/>
    <origin xyz="0.05 0 0.3" rpy="1.2 -0.5 2.0"/><axis xyz="0.6 0 0.8"/>
    <limit lower="-0.1" upper="0.2" effort="200" velocity="0.5"/>
  </joint>
  <link name="l2">
    <inertial><origin xyz="0 0 0.1"/><mass value="1.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.005"/></inertial>
    <collision><origin xyz="0 0.01 0.05"/><geometry><sphere radius="0.06"/></geometry></collision>
    <visual><geometry><sphere radius="0.06"/></geometry></visual>
  </link>
  <joint name="j3" type="continuous">
    <parent link="l2"/><child link="l3"/>
    <origin xyz="0 0.1 0.2" rpy="-0.7 0.3 0.1"/><axis xyz="1 0 0"/>
    <limit/>
  </joint>
  <link name="l3">
    <inertial><origin xyz="0 0 0.05" rpy="0 1.5707963267948966 0"/><mass value="1"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.003" iyz="0" izz="0.002"/></inertial>
    <collision><origin xyz="0 0 0.05" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.04" length="0.12"/></geometry></collision>
  </link>
  <joint name="j4" type="fixed">
    <parent link="l3"/><child link="tool"/>
    <origin xyz="0 0.05 0.2" rpy="0.5 2.0 -1.0"/>
  </joint>
  <link name="tool">
    <inertial><mass value="0.2"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial>
    <collision><geometry><box size="0.04 0.04 0.02"/></geometry></collision>
  </link>
</robot>
