<!-- expect: part_map_duplicate_motor.parts.xml:6: duplicate motor 'shoulder' -->
<robot name="r">
  <link name="torso"/>
  <link name="arm"/>
  <joint name="shoulder" type="revolute">
    <parent link="torso"/><child link="arm"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
</robot>
