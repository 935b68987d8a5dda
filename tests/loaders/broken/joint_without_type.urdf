<!-- expect: joint_without_type.urdf:5: <joint> needs a type= -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="j">
    <parent link="a"/><child link="b"/>
  </joint>
</robot>
