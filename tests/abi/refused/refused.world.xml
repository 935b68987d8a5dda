<world name="refused" seed="1">
  <physics plugin="physics_ode" step="0.001"/>
  <plugins>
    <plugin name="@name@"/>
  </plugins>
</world>
