<!-- expect: not_xml.urdf:3: not a well-formed XML URDF -->
<robot name="broken">
  <link name="a">
    <visual><geometry><box size="1 1 1"/></geometry></visual>
  </lnk>
</robot>
