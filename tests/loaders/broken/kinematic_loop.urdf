<!-- expect: kinematic_loop.urdf:8: link 'c' already has parent joint 'b_to_c' -->
<robot name="r">
  <link name="a"/>
  <link name="b"/>
  <link name="c"/>
  <joint name="a_to_b" type="fixed"><parent link="a"/><child link="b"/></joint>
  <joint name="b_to_c" type="fixed"><parent link="b"/><child link="c"/></joint>
  <joint name="a_to_c" type="fixed"><parent link="a"/><child link="c"/></joint>
</robot>
