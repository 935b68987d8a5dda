<!-- expect: unknown_shape.world.xml:3: unknown shape 'cone' -->
<world name="w">
  <object name="c" shape="cone" xyz="0 0 1" mass="1"/>
</world>
