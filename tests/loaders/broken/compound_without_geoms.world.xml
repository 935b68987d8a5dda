<!-- expect: compound_without_geoms.world.xml:3: object 'basket' has no shape: give shape="box|sphere|cylinder" or <geom> children -->
<world name="w">
  <object name="basket" xyz="0 0 1" mass="1"/>
</world>
