<?xml version="1.0"?>
<!-- Compound objects fall onto the ground: a dumbbell (two 0.1 m spheres on a rod) must come to
     rest with its frame 0.1 m up, and a tower of two cubes (centre of mass 0.15 m above its
     frame) must stand on its lower cube with its frame 0.05 m up. -->
<world name="compound_drop" seed="1" gravity="0 0 -9.81" ground="true">
  <physics plugin="physics_ode" step="0.001" iterations="50"/>
  <object name="dumbbell" xyz="0 0 0.5" mass="2" color="0 0 1">
    <geom shape="sphere" radius="0.1" xyz="-0.2 0 0"/>
    <geom shape="sphere" radius="0.1" xyz="0.2 0 0"/>
    <geom shape="cylinder" radius="0.01" length="0.3" rpy="0 1.5707963267948966 0"/>
  </object>
  <object name="tower" xyz="1 0 0.2" mass="1">
    <geom shape="box" size="0.1 0.1 0.1"/>
    <geom shape="box" size="0.1 0.1 0.1" xyz="0 0 0.1"/>
  </object>
</world>
