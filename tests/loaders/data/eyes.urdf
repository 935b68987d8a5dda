<robot name="eyes">
  <link name="head"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <link name="l_eye"><inertial><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial></link>
  <link name="r_eye"><inertial><mass value="0.01"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial></link>
  <joint name="l_eye_yaw" type="revolute">
    <origin xyz="0.05 0.034 0"/><parent link="head"/><child link="l_eye"/><axis xyz="0 0 1"/>
    <limit lower="-0.6" upper="0.6" effort="1" velocity="5"/>
  </joint>
  <joint name="r_eye_yaw" type="revolute">
    <origin xyz="0.05 -0.034 0"/><parent link="head"/><child link="r_eye"/><axis xyz="0 0 1"/>
    <limit lower="-0.6" upper="0.6" effort="1" velocity="5"/>
  </joint>
</robot>
