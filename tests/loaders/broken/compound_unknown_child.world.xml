<!-- expect: compound_unknown_child.world.xml:5: <joint> inside <object> -->
<world name="w">
  <object name="bear" xyz="0 0 1" mass="1">
    <geom shape="sphere" radius="0.05"/>
    <joint name="neck"/>
  </object>
</world>
