<?xml version="1.0"?>
<!-- Test world: icub_probe runs its "hold" scenario on the iCub under icub_control. -->
<world name="icub_hold" seed="1" gravity="0 0 -9.81" ground="true">
  <!-- position_gains: the integral (ki 50, acting within 3 deg of the target) removes the
       slow sag of the torso under the upper body's weight that QuickStep leaves (0.63 deg in 15 s
       with ki 1; docs/icub.md). -->
  <physics plugin="physics_ode" step="0.001" position_gains="20 50 0" substeps="1" solver="quickstep" iterations="50"
           erp="0.2" cfm="1e-5" mu="0.8" bounce="0.0"/>
  <robot name="icub" urdf="../../../robots/icub.urdf" xyz="0 0 1.0" rpy="0 0 0" base="fixed"/>

  <plugins>
    <plugin name="icub_control" rate="100"></plugin>
    <plugin name="icub_probe" rate="100"><param name="scenario" value="hold"/></plugin>
  </plugins>
</world>
