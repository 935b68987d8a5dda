<?xml version="1.0"?>
<!-- Test world: icub_probe runs its "touch" scenario on the iCub under icub_control. The box
     top is 1.5 cm below the left fingertips at home; pitching the torso 25 deg lowers them about 5 cm. -->
<world name="icub_touch" seed="1" gravity="0 0 -9.81" ground="true">
  <physics plugin="physics_ode" step="0.001" substeps="1" solver="quickstep" iterations="50"
           erp="0.2" cfm="1e-5" mu="0.8" bounce="0.0"/>
  <robot name="icub" urdf="../../../robots/icub.urdf" xyz="0 0 0.61" rpy="0 0 0" base="fixed"/>
  <object name="touch_box" shape="box" size="0.24 0.12 0.06" xyz="0.07 0.255 0.385" rpy="0 0 0" mass="0" color="0.2 0.6 0.9 1" static="true"/>
  <plugins>
    <plugin name="icub_control" rate="100"></plugin>
    <plugin name="icub_probe" rate="100"><param name="scenario" value="touch"/></plugin>
  </plugins>
</world>
