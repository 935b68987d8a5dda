<!-- expect: duplicate_link.urdf:5: duplicate link 'arm' -->
<robot name="r">
  <link name="base"/>
  <link name="arm"/>
  <link name="arm"/>
  <joint name="j" type="fixed"><parent link="base"/><child link="arm"/></joint>
</robot>
