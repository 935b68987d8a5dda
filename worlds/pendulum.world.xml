<?xml version="1.0"?>
<!-- A pendulum released from 0.3 rad: the robot is rolled by 0.3 rad about the hinge axis, so
     the bob starts off the vertical and swings freely (physics_ode leaves joints idle until a
     command arrives). Small-angle period about 1.42 s. -->
<world name="pendulum" seed="1" gravity="0 0 -9.81" ground="true">
  <physics plugin="physics_ode" step="0.001" substeps="1" solver="quickstep" iterations="50"
           erp="0.2" cfm="1e-5" mu="0.8" bounce="0.0"/>
  <light position="2 -2 4" color="1 1 1" directional="false"/>
  <robot name="pendulum" urdf="../robots/pendulum.urdf" xyz="0 0 1.2" rpy="0.3 0 0" base="fixed"/>
</world>
