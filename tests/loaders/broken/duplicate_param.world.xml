<!-- expect: duplicate_param.world.xml:6: parameter 'ports' of 'log' is given twice -->
<world name="w">
  <plugins>
    <plugin name="logger" instance="log">
      <param name="ports" value="/a"/>
      <param name="ports" value="/b"/>
    </plugin>
  </plugins>
</world>
