<world name="counter" seed="3" gravity="0 0 -9.81" ground="true">
  <physics plugin="physics_ode" step="0.001"/>
  <object name="box" shape="box" size="0.1 0.1 0.1" xyz="0 0 0.5" mass="0.5" color="0 0 1 1"/>
  <plugins>
    <plugin name="step_counter" rate="100">
      <param name="body" value="box"/>
    </plugin>
  </plugins>
</world>
