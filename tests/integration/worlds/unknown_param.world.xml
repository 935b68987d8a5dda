<world name="unknown_param" seed="1">
  <physics plugin="physics_ode" step="0.001"/>
  <plugins>
    <plugin name="port_recorder" instance="recorder">
      <param name="ports" value="/physics/poses"/>
      <param name="prots" value="typo"/>
      <param name="types" value="poses"/>
    </plugin>
  </plugins>
</world>
