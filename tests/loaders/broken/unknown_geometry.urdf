<!-- expect: unknown_geometry.urdf:6: unknown geometry <capsule> -->
<robot name="r">
  <link name="a">
    <collision>
      <geometry>
        <capsule radius="0.1" length="0.3"/>
      </geometry>
    </collision>
  </link>
</robot>
