<!-- expect: two_roots.urdf:5: robot 'r' has several root links ('base' and 'stray') -->
<robot name="r">
  <link name="base"/>
  <link name="arm"/>
  <link name="stray"/>
  <joint name="j" type="fixed"><parent link="base"/><child link="arm"/></joint>
</robot>
