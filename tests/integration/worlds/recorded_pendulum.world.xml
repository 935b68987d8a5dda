<!-- A pendulum pushed by a seeded random torque, recorded at full precision. -->
<world name="recorded_pendulum" seed="5" gravity="0 0 -9.81" ground="false">
  <physics plugin="physics_ode" step="0.001"/>
  <robot name="pendulum" urdf="../../../robots/pendulum.urdf" xyz="0 0 2" base="fixed"/>
  <plugins>
    <plugin name="random_push" rate="50"/>
    <plugin name="port_recorder" instance="recorder" rate="100">
      <param name="ports" value="/pendulum/state /physics/poses"/>
      <param name="types" value="joint_state poses"/>
    </plugin>
  </plugins>
</world>
