<?xml version="1.0"?>
<!-- A two-link arm whose poses, anchors and axes the tests compute by hand. -->
<robot name="arm">
  <link name="base">
    <inertial>
      <mass value="2.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/>
    </inertial>
    <collision><geometry><box size="0.2 0.2 0.1"/></geometry></collision>
  </link>
  <link name="upper_arm">
    <inertial>
      <origin xyz="0.1 0 0" rpy="0 0 1.5707963267948966"/>
      <mass value="1.0"/>
      <inertia ixx="1" ixy="0" ixz="0" iyy="2" iyz="0" izz="3"/>
    </inertial>
    <visual>
      <origin xyz="0.15 0 0"/>
      <geometry><cylinder radius="0.03" length="0.3"/></geometry>
      <material name="blue"/>
    </visual>
  </link>
  <link name="forearm">
    <inertial>
      <mass value="0.5"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
    <visual><geometry><sphere radius="0.05"/></geometry></visual>
    <collision><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <link name="tool"/>
  <material name="blue"><color rgba="0 0 1 1"/></material>
  <joint name="shoulder" type="revolute">
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
    <parent link="base"/>
    <child link="upper_arm"/>
    <axis xyz="0 1 0"/>
    <limit lower="-1.5" upper="2.0" effort="20" velocity="3"/>
    <dynamics damping="0.1" friction="0.05"/>
  </joint>
  <joint name="elbow" type="continuous">
    <origin xyz="0.3 0 0" rpy="1.5707963267948966 0 0"/>
    <parent link="upper_arm"/>
    <child link="forearm"/>
    <axis xyz="0 0 2"/>
  </joint>
  <joint name="tool_mount" type="fixed">
    <origin xyz="0.1 0 0"/>
    <parent link="forearm"/>
    <child link="tool"/>
  </joint>
</robot>
