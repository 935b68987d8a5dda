<!-- expect: planar_joint.urdf:5: joint 'slide' has type 'planar', which cubsim does not support -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="slide" type="planar">
    <parent link="a"/><child link="b"/>
  </joint>
</robot>
