<!-- expect: duplicate_object.world.xml:4: duplicate robot or object name 'box' -->
<world name="w">
  <object name="box" shape="box" size="1 1 1" xyz="0 0 1" mass="1"/>
  <object name="box" shape="box" size="1 1 1" xyz="0 0 3" mass="1"/>
</world>
