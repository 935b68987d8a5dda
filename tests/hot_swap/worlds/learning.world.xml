<?xml version="1.0"?>
<!-- A pendulum at rest beside a learner that trains every step: the world for hot-swap tests. -->
<world name="learning" seed="11" gravity="0 0 -9.81" ground="false">
  <physics plugin="physics_ode" step="0.001"/>
  <robot name="pendulum" urdf="../../../robots/pendulum.urdf" xyz="0 0 2" base="fixed"/>
  <plugins>
    <plugin name="swap_learner" instance="learner" rate="1000"/>
  </plugins>
</world>
