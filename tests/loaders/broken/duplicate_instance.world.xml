<!-- expect: duplicate_instance.world.xml:5: duplicate plugin instance 'log' -->
<world name="w">
  <plugins>
    <plugin name="logger" instance="log"/>
    <plugin name="recorder" instance="log"/>
  </plugins>
</world>
