<?xml version="1.0"?>
<!-- A pendulum beside a plugin that reports a seeded draw and crashes on one chosen seed. -->
<world name="crash" seed="100" gravity="0 0 -9.81" ground="false">
  <physics plugin="physics_ode" step="0.001"/>
  <robot name="pendulum" urdf="../../../robots/pendulum.urdf" xyz="0 0 2" base="fixed"/>
  <plugins>
    <plugin name="seeded_crasher" instance="crasher" rate="100"/>
  </plugins>
</world>
