<!-- expect: nan_mass.urdf:5: value='nan': 'nan' is not a finite number -->
<robot name="r">
  <link name="arm">
    <inertial>
      <mass value="nan"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
</robot>
