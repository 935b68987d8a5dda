<!-- expect: unknown_initial_joint.world.xml:3: joints="... elbo=0.3 ...": write JOINT=POSITION for a movable joint -->
<world name="w">
  <robot name="bot" urdf="../data/two_link_arm.urdf" joints="elbo=0.3"/>
</world>
