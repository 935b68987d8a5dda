<?xml version="1.0"?>
<!-- A simple pendulum: a fixed base, a hinge about x, and a 1 kg bob 0.5 m below the hinge on
     a light rod. Small-angle period 2*pi*sqrt(0.5 / 9.81) = 1.419 s. -->
<robot name="pendulum">
  <material name="steel"><color rgba="0.6 0.6 0.65 1"/></material>
  <material name="red"><color rgba="0.9 0.1 0.1 1"/></material>

  <link name="base">
    <inertial>
      <mass value="2.0"/>
      <inertia ixx="0.004" ixy="0" ixz="0" iyy="0.004" iyz="0" izz="0.004"/>
    </inertial>
    <visual>
      <geometry><box size="0.1 0.1 0.1"/></geometry>
      <material name="steel"/>
    </visual>
  </link>

  <joint name="hinge" type="revolute">
    <parent link="base"/>
    <child link="arm"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="-3.0" upper="3.0" effort="20" velocity="20"/>
  </joint>

  <link name="arm">
    <!-- The bob (a solid 3 cm sphere) carries the mass; the rod is massless. -->
    <inertial>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="3.6e-4" ixy="0" ixz="0" iyy="3.6e-4" iyz="0" izz="3.6e-4"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.005" length="0.5"/></geometry>
      <material name="steel"/>
    </visual>
    <visual>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
      <material name="red"/>
    </visual>
    <collision>
      <origin xyz="0 0 -0.5" rpy="0 0 0"/>
      <geometry><sphere radius="0.03"/></geometry>
    </collision>
  </link>
</robot>
