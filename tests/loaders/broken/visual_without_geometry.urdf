<!-- expect: visual_without_geometry.urdf:4: <visual> needs <geometry> -->
<robot name="r">
  <link name="a">
    <visual>
      <origin xyz="0 0 0"/>
    </visual>
  </link>
</robot>
