<!-- expect: box_two_sizes.world.xml:3: size='0.1 0.1' has 2 number(s), expected 3 -->
<world name="w">
  <object name="box" shape="box" size="0.1 0.1" xyz="0 0 1" mass="1"/>
</world>
