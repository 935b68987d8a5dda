<!-- expect: dynamic_without_mass.world.xml:3: dynamic object 'can' needs mass= -->
<world name="w">
  <object name="can" shape="cylinder" radius="0.03" length="0.1" xyz="0 0 1"/>
</world>
