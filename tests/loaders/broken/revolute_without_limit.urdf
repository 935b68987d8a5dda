<!-- expect: revolute_without_limit.urdf:5: joint 'elbow' is revolute or prismatic and needs <limit -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="elbow" type="revolute">
    <parent link="a"/><child link="b"/>
  </joint>
</robot>
