<!-- expect: dangling_child.urdf:4: joint 'wrist' refers to link 'hand', which does not exist -->
<robot name="r">
  <link name="forearm"/>
  <joint name="wrist" type="fixed">
    <parent link="forearm"/><child link="hand"/>
  </joint>
</robot>
