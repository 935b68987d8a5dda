<!-- expect: compound_bad_geom_size.world.xml:5: object 'bear' sizes must be > 0 m -->
<world name="w">
  <object name="bear" xyz="0 0 1" mass="1">
    <geom shape="sphere" radius="0.05"/>
    <geom shape="box" size="0.1 0 0.1"/>
  </object>
</world>
