<!-- expect: dangling_parent.urdf:6: joint 'hip' refers to link 'pelvis', which does not exist -->
<robot name="r">
  <link name="thigh"/>
  <link name="root"/>
  <joint name="fix" type="fixed"><parent link="root"/><child link="thigh"/></joint>
  <joint name="hip" type="fixed">
    <parent link="pelvis"/><child link="thigh"/>
  </joint>
</robot>
