<!-- expect: floating_joint.urdf:5: joint 'free' has type 'floating', which cubsim does not support -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <joint name="free" type="floating">
    <parent link="a"/><child link="b"/>
  </joint>
</robot>
