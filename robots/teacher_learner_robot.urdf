<?xml version="1.0"?>
<!-- The teacher and the learner of the NMFT imitation experiment (thesis section 4.1, Table 4,
     Figures 10 and 11): a base box on four hinged wheels, a torso, a neck and a head (fixed), and
     two three-segment arms with three hinges each - 10 degrees of freedom. Sizes are Table 4's
     (metres); masses are chosen here. The arm geometry and joint conventions are the ones
     plugins/nmft/include/nmft/teacher_robot.hpp computes poses with:
       shoulder  yaw about the vertical, 0 = arm sideways, +90 deg = forward
       upper_arm elevation, 0 = horizontal, +90 deg = up
       elbow     flexion in the elevation plane, 0 = straight
     The root link (base) sits with its centre 0.25 m up when the world places the robot at z = 0.25;
     the shoulder cubes' centres are then 1.05 m up. -->
<robot name="teacher_learner_robot">
  <material name="grey"><color rgba="0.7 0.7 0.72 1"/></material>
  <material name="dark"><color rgba="0.15 0.15 0.15 1"/></material>
  <material name="blue"><color rgba="0.2 0.35 0.8 1"/></material>
  <material name="orange"><color rgba="0.9 0.5 0.1 1"/></material>
  <link name="base">
    <inertial><origin xyz="0 0 0"/><mass value="10"/>
      <inertia ixx="0.520833" ixy="0" ixz="0" iyy="0.520833" iyz="0" izz="0.9375"/></inertial>
    <visual><origin xyz="0 0 0"/><geometry><box size="0.75 0.75 0.25"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.75 0.75 0.25"/></geometry></collision>
  </link>
  <joint name="wheel_front_left" type="continuous">
    <parent link="base"/><child link="wheel_front_left_link"/>
    <origin xyz="0.25 0.5 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.05" friction="0"/>
  </joint>
  <link name="wheel_front_left_link">
    <inertial><mass value="1"/>
      <inertia ixx="0.0208333" ixy="0" ixz="0" iyy="0.03125" iyz="0" izz="0.0208333"/></inertial>
    <visual><origin rpy="1.5707963267949 0 0"/><geometry><cylinder radius="0.25" length="0.25"/></geometry><material name="dark"/></visual>
    <collision><origin rpy="1.5707963267949 0 0"/><geometry><cylinder radius="0.25" length="0.25"/></geometry></collision>
  </link>
  <joint name="wheel_front_right" type="continuous">
    <parent link="base"/><child link="wheel_front_right_link"/>
    <origin xyz="0.25 -0.5 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.05" friction="0"/>
  </joint>
  <link name="wheel_front_right_link">
    <inertial><mass value="1"/>
      <inertia ixx="0.0208333" ixy="0" ixz="0" iyy="0.03125" iyz="0" izz="0.0208333"/></inertial>
    <visual><origin rpy="1.5707963267949 0 0"/><geometry><cylinder radius="0.25" length="0.25"/></geometry><material name="dark"/></visual>
    <collision><origin rpy="1.5707963267949 0 0"/><geometry><cylinder radius="0.25" length="0.25"/></geometry></collision>
  </link>
  <joint name="wheel_rear_left" type="continuous">
    <parent link="base"/><child link="wheel_rear_left_link"/>
    <origin xyz="-0.25 0.5 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.05" friction="0"/>
  </joint>
  <link name="wheel_rear_left_link">
    <inertial><mass value="1"/>
      <inertia ixx="0.0208333" ixy="0" ixz="0" iyy="0.03125" iyz="0" izz="0.0208333"/></inertial>
    <visual><origin rpy="1.5707963267949 0 0"/><geometry><cylinder radius="0.25" length="0.25"/></geometry><material name="dark"/></visual>
    <collision><origin rpy="1.5707963267949 0 0"/><geometry><cylinder radius="0.25" length="0.25"/></geometry></collision>
  </link>
  <joint name="wheel_rear_right" type="continuous">
    <parent link="base"/><child link="wheel_rear_right_link"/>
    <origin xyz="-0.25 -0.5 0" rpy="0 0 0"/>
    <axis xyz="0 1 0"/>
    <dynamics damping="0.05" friction="0"/>
  </joint>
  <link name="wheel_rear_right_link">
    <inertial><mass value="1"/>
      <inertia ixx="0.0208333" ixy="0" ixz="0" iyy="0.03125" iyz="0" izz="0.0208333"/></inertial>
    <visual><origin rpy="1.5707963267949 0 0"/><geometry><cylinder radius="0.25" length="0.25"/></geometry><material name="dark"/></visual>
    <collision><origin rpy="1.5707963267949 0 0"/><geometry><cylinder radius="0.25" length="0.25"/></geometry></collision>
  </link>
  <joint name="torso_fixed" type="fixed">
    <parent link="base"/><child link="torso"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
  </joint>
  <link name="torso">
    <inertial><origin xyz="0 0 0"/><mass value="3"/>
      <inertia ixx="0.15625" ixy="0" ixz="0" iyy="0.15625" iyz="0" izz="0.03125"/></inertial>
    <visual><origin xyz="0 0 0"/><geometry><box size="0.25 0.25 0.75"/></geometry><material name="blue"/></visual>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.25 0.25 0.75"/></geometry></collision>
  </link>
  <joint name="neck_fixed" type="fixed">
    <parent link="torso"/><child link="neck"/>
    <origin xyz="0 0 0.5" rpy="0 0 0"/>
  </joint>
  <link name="neck">
    <inertial><origin xyz="0 0 0"/><mass value="0.3"/>
      <inertia ixx="0.003125" ixy="0" ixz="0" iyy="0.003125" iyz="0" izz="0.003125"/></inertial>
    <visual><origin xyz="0 0 0"/><geometry><box size="0.25 0.25 0.25"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.25 0.25 0.25"/></geometry></collision>
  </link>
  <joint name="head_fixed" type="fixed">
    <parent link="neck"/><child link="head"/>
    <origin xyz="0 0 0.25" rpy="0 0 0"/>
  </joint>
  <link name="head">
    <inertial><origin xyz="0 0 0"/><mass value="0.5"/>
      <inertia ixx="0.00520833" ixy="0" ixz="0" iyy="0.00770833" iyz="0" izz="0.00770833"/></inertial>
    <visual><origin xyz="0 0 0"/><geometry><box size="0.35 0.25 0.25"/></geometry><material name="orange"/></visual>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.35 0.25 0.25"/></geometry></collision>
  </link>
  <joint name="left_shoulder" type="revolute">
    <parent link="torso"/><child link="left_shoulder_link"/>
    <origin xyz="0 0.25 0.3" rpy="0 0 1.5707963267949"/>
    <axis xyz="0 0 -1"/>
    <limit lower="-1.570796" upper="1.570796" effort="200" velocity="3"/>
    <dynamics damping="0.05" friction="0"/>
  </joint>
  <link name="left_shoulder_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.3"/>
      <inertia ixx="0.003125" ixy="0" ixz="0" iyy="0.003125" iyz="0" izz="0.003125"/></inertial>
    <visual><origin xyz="0 0 0"/><geometry><box size="0.25 0.25 0.25"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.25 0.25 0.25"/></geometry></collision>
  </link>
  <joint name="left_upper_arm" type="revolute">
    <parent link="left_shoulder_link"/><child link="left_upper_arm_link"/>
    <origin xyz="0.125 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.570796" upper="1.570796" effort="200" velocity="3"/>
    <dynamics damping="0.05" friction="0"/>
  </joint>
  <link name="left_upper_arm_link">
    <inertial><origin xyz="0.375 0 0"/><mass value="0.5"/>
      <inertia ixx="0.00520833" ixy="0" ixz="0" iyy="0.0260417" iyz="0" izz="0.0260417"/></inertial>
    <visual><origin xyz="0.375 0 0"/><geometry><box size="0.75 0.25 0.25"/></geometry><material name="blue"/></visual>
    <collision><origin xyz="0.375 0 0"/><geometry><box size="0.75 0.25 0.25"/></geometry></collision>
  </link>
  <joint name="left_elbow" type="revolute">
    <parent link="left_upper_arm_link"/><child link="left_lower_arm_link"/>
    <origin xyz="0.75 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="2.356194" effort="200" velocity="3"/>
    <dynamics damping="0.05" friction="0"/>
  </joint>
  <link name="left_lower_arm_link">
    <inertial><origin xyz="0.375 0 0"/><mass value="0.5"/>
      <inertia ixx="0.00520833" ixy="0" ixz="0" iyy="0.0260417" iyz="0" izz="0.0260417"/></inertial>
    <visual><origin xyz="0.375 0 0"/><geometry><box size="0.75 0.25 0.25"/></geometry><material name="orange"/></visual>
    <collision><origin xyz="0.375 0 0"/><geometry><box size="0.75 0.25 0.25"/></geometry></collision>
  </link>
  <joint name="right_shoulder" type="revolute">
    <parent link="torso"/><child link="right_shoulder_link"/>
    <origin xyz="0 -0.25 0.3" rpy="0 0 -1.5707963267949"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.570796" upper="1.570796" effort="200" velocity="3"/>
    <dynamics damping="0.05" friction="0"/>
  </joint>
  <link name="right_shoulder_link">
    <inertial><origin xyz="0 0 0"/><mass value="0.3"/>
      <inertia ixx="0.003125" ixy="0" ixz="0" iyy="0.003125" iyz="0" izz="0.003125"/></inertial>
    <visual><origin xyz="0 0 0"/><geometry><box size="0.25 0.25 0.25"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0"/><geometry><box size="0.25 0.25 0.25"/></geometry></collision>
  </link>
  <joint name="right_upper_arm" type="revolute">
    <parent link="right_shoulder_link"/><child link="right_upper_arm_link"/>
    <origin xyz="0.125 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="-1.570796" upper="1.570796" effort="200" velocity="3"/>
    <dynamics damping="0.05" friction="0"/>
  </joint>
  <link name="right_upper_arm_link">
    <inertial><origin xyz="0.375 0 0"/><mass value="0.5"/>
      <inertia ixx="0.00520833" ixy="0" ixz="0" iyy="0.0260417" iyz="0" izz="0.0260417"/></inertial>
    <visual><origin xyz="0.375 0 0"/><geometry><box size="0.75 0.25 0.25"/></geometry><material name="blue"/></visual>
    <collision><origin xyz="0.375 0 0"/><geometry><box size="0.75 0.25 0.25"/></geometry></collision>
  </link>
  <joint name="right_elbow" type="revolute">
    <parent link="right_upper_arm_link"/><child link="right_lower_arm_link"/>
    <origin xyz="0.75 0 0" rpy="0 0 0"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="2.356194" effort="200" velocity="3"/>
    <dynamics damping="0.05" friction="0"/>
  </joint>
  <link name="right_lower_arm_link">
    <inertial><origin xyz="0.375 0 0"/><mass value="0.5"/>
      <inertia ixx="0.00520833" ixy="0" ixz="0" iyy="0.0260417" iyz="0" izz="0.0260417"/></inertial>
    <visual><origin xyz="0.375 0 0"/><geometry><box size="0.75 0.25 0.25"/></geometry><material name="orange"/></visual>
    <collision><origin xyz="0.375 0 0"/><geometry><box size="0.75 0.25 0.25"/></geometry></collision>
  </link>
</robot>
