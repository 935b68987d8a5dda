<!-- expect: bad_base.world.xml:3: base="floating" is not fixed or free -->
<world name="w">
  <robot name="bot" urdf="../data/two_link_arm.urdf" base="floating"/>
</world>
