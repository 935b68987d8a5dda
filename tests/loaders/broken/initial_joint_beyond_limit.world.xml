<!-- expect: initial_joint_beyond_limit.world.xml:3: joint 'shoulder' = 2.5 is outside its limits -->
<world name="w">
  <robot name="bot" urdf="../data/two_link_arm.urdf" joints="shoulder=2.5"/>
</world>
