<!-- expect: limit_without_upper.urdf:7: <limit> of joint 'slide' needs upper= -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="slide" type="prismatic">
    <parent link="a"/><child link="b"/>
    <limit lower="0" effort="10" velocity="1"/>
  </joint>
</robot>
