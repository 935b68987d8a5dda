<!-- expect: negative_radius.world.xml:3: object 'ball' sizes must be > 0 m -->
<world name="w">
  <object name="ball" shape="sphere" radius="-0.1" xyz="0 0 1" mass="1"/>
</world>
