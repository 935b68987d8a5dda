<!-- NMFT concept formation (thesis chapter 4). Pick the simulation with
     cubsim run worlds/nmft.world.xml --set nmft.simulation=N --report r.json   (N = 1..6).
     The plugin runs the whole simulation when the run starts, writes the field plot into the
     output folder and ends the run. -->
<world name="nmft" seed="1" gravity="0 0 -9.81" ground="true">
  <physics plugin="physics_ode" step="0.01"/>
  <plugins>
    <plugin name="nmft" rate="100">
      <param name="simulation" value="1"/>
    </plugin>
  </plugins>
</world>
