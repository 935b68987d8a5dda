<!-- expect: missing_urdf.world.xml:3: URDF file 'robots/nowhere.urdf' not found -->
<world name="w">
  <robot name="bot" urdf="robots/nowhere.urdf"/>
</world>
