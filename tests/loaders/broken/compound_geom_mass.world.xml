<!-- expect: compound_geom_mass.world.xml:4: unknown attribute mass= on <geom> -->
<world name="w">
  <object name="bear" xyz="0 0 1" mass="1">
    <geom shape="sphere" radius="0.05" mass="0.5"/>
  </object>
</world>
