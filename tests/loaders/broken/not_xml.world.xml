<!-- expect: not_xml.world.xml:3: not a well-formed XML world file -->
<world name="w">
  <object name="box" shape="box" size="1 1 1" mass="1">
</world>
