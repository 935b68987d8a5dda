<!-- expect: zero_step.world.xml:3: step must be > 0 seconds -->
<world name="w">
  <physics plugin="physics_ode" step="0"/>
</world>
