<!-- expect: two_physics.world.xml:4: a world has at most one <physics> element -->
<world name="w">
  <physics step="0.001"/>
  <physics step="0.002"/>
</world>
