<!-- expect: plugin_without_name.world.xml:4: <plugin> needs a name= -->
<world name="w">
  <plugins>
    <plugin instance="log" rate="10"/>
  </plugins>
</world>
