<!-- expect: unknown_attribute.world.xml:3: unknown attribute colour= on <object> -->
<world name="w">
  <object name="box" shape="box" size="1 1 1" xyz="0 0 1" mass="1" colour="1 0 0"/>
</world>
