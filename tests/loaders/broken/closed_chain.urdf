<!-- expect: closed_chain.urdf:6: joint 'c_to_b' is part of a kinematic loop -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <joint name="c_to_b" type="fixed"><parent link="c"/><child link="b"/></joint>
  <joint name="b_to_c" type="fixed"><parent link="b"/><child link="c"/></joint>
</robot>
