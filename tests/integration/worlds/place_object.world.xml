<?xml version="1.0"?>
<!-- A ball falls; at 0.5 s the place_object test plugin puts it at rest 2 m up, away from
     everything, and tries (and must fail) to move a link of the pendulum robot. -->
<world name="place_object" seed="1" gravity="0 0 -9.81" ground="true">
  <physics plugin="physics_ode" step="0.001"/>
  <robot name="pendulum" urdf="../../../robots/pendulum.urdf" xyz="0 0 1.2" rpy="0 0 0" base="fixed"/>
  <object name="ball" shape="sphere" radius="0.05" xyz="3 0 1" rpy="0 0 0" mass="0.1" static="false"/>
  <plugins>
    <plugin name="place_object">
      <param name="object" value="ball"/>
      <param name="link" value="pendulum/arm"/>
      <param name="xyz" value="3 1 2"/>
    </plugin>
  </plugins>
</world>
