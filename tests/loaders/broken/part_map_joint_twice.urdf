<!-- expect: part_map_joint_twice.parts.xml:3: joint 'shoulder' appears twice in one motor -->
<robot name="r">
  <link name="torso"/>
  <link name="arm"/>
  <joint name="shoulder" type="revolute">
    <parent link="torso"/><child link="arm"/>
    <limit lower="-1" upper="1" effort="10" velocity="1"/>
  </joint>
</robot>
