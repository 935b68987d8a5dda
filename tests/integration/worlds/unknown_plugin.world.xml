<world name="unknown_plugin" seed="1">
  <physics plugin="physics_ode" step="0.001"/>
  <object name="box" shape="box" size="0.1 0.1 0.1" xyz="0 0 0.5" mass="1"/>
  <plugins>
    <plugin name="no_such_plugin"/>
  </plugins>
</world>
