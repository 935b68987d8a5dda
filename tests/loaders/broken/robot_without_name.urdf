<!-- expect: robot_without_name.urdf:2: <robot> needs a name= -->
<robot>
  <link name="a"/>
</robot>
