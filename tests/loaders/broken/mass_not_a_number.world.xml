<!-- expect: mass_not_a_number.world.xml:3: mass='heavy': 'heavy' is not a number -->
<world name="w">
  <object name="box" shape="box" size="1 1 1" xyz="0 0 1" mass="heavy"/>
</world>
