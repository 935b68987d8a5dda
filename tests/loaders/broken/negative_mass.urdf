<!-- expect: negative_mass.urdf:5: link 'arm' has a negative mass -->
<robot name="r">
  <link name="arm">
    <inertial>
      <mass value="-1.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
</robot>
