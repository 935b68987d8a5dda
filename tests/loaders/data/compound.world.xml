<?xml version="1.0"?>
<!-- A dumbbell: two 0.1 m spheres 0.4 m apart on x, joined by a thin rod, as one body. -->
<world name="compound">
  <object name="dumbbell" xyz="0 0 1" mass="2" color="0 0 1">
    <geom shape="sphere" radius="0.1" xyz="-0.2 0 0"/>
    <geom shape="sphere" radius="0.1" xyz="0.2 0 0" color="1 0 0"/>
    <geom shape="cylinder" radius="0.01" length="0.3" xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
  </object>
  <object name="lopsided" xyz="1 0 1" mass="1">
    <geom shape="box" size="0.1 0.1 0.1" xyz="0 0 0"/>
    <geom shape="box" size="0.1 0.1 0.1" xyz="0 0 0.3"/>
  </object>
</world>
