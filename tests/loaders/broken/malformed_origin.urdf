<!-- expect: malformed_origin.urdf:6: xyz='1.0 abc 0': 'abc' is not a number -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j" type="fixed">
    <origin xyz="1.0 abc 0"/>
    <parent link="a"/><child link="b"/>
  </joint>
</robot>
