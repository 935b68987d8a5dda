<?xml version="1.0"?>
<!-- Test world: icub_probe runs its "inertial" scenario on the iCub under icub_control. -->
<world name="icub_inertial" seed="1" gravity="0 0 -9.81" ground="true">
  <physics plugin="physics_ode" step="0.001" position_gains="20 50 0" substeps="1" solver="quickstep" iterations="50"
           erp="0.2" cfm="1e-5" mu="0.8" bounce="0.0"/>
  <robot name="icub" urdf="../../../robots/icub.urdf" xyz="0 0 1.0" rpy="0 0 0" base="fixed"/>

  <plugins>
    <plugin name="icub_control" rate="100"><param name="home_head" value="30 0 0 0 0 0"/></plugin>
    <plugin name="icub_probe" rate="100"><param name="scenario" value="inertial"/></plugin>
  </plugins>
</world>
