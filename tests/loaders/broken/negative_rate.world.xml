<!-- expect: negative_rate.world.xml:4: rate must be >= 0 Hz -->
<world name="w">
  <plugins>
    <plugin name="logger" rate="-5"/>
  </plugins>
</world>
