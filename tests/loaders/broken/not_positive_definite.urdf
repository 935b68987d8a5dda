<!-- expect: not_positive_definite.urdf:6: inertia of link 'arm' is not positive definite -->
<robot name="r">
  <link name="arm">
    <inertial>
      <mass value="1"/>
      <inertia ixx="0.01" ixy="0.5" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
</robot>
