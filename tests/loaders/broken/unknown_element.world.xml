<!-- expect: unknown_element.world.xml:4: unknown element <terrain> -->
<world name="w">
  <object name="box" shape="box" size="1 1 1" xyz="0 0 1" mass="1"/>
  <terrain file="hills.png"/>
</world>
