<!-- expect: box_two_sizes.urdf:5: size='0.1 0.2' has 2 number(s), expected 3 -->
<robot name="r">
  <link name="a">
    <collision>
      <geometry><box size="0.1 0.2"/></geometry>
    </collision>
  </link>
</robot>
