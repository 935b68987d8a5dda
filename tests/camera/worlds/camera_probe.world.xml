<?xml version="1.0"?>
<!-- Test world: the iCub looks at a small red sphere (left of centre, 0.6 m ahead), a blue one on
     the midline and a distant green sphere; camera_probe measures where they appear in both eyes. -->
<world name="camera_probe" seed="1" gravity="0 0 -9.81" ground="true">
  <physics plugin="physics_ode" step="0.001" substeps="1" solver="quickstep" iterations="50"
           erp="0.2" cfm="1e-5" mu="0.8" bounce="0.0"/>
  <light position="1.5 -1.0 2.5" color="1 1 1" directional="false"/>
  <robot name="icub" urdf="../../../robots/icub.urdf" xyz="0 0 0.61" rpy="0 0 0" base="fixed"/>
  <object name="near_red" shape="sphere" radius="0.012" xyz="0.65 0.08 0.98" rpy="0 0 0" mass="0"
          color="0.9 0.05 0.05 1" static="true"/>
  <object name="far_green" shape="sphere" radius="0.1" xyz="6.0 0.3 1.3" rpy="0 0 0" mass="0"
          color="0.05 0.8 0.1 1" static="true"/>
  <!-- On the midline, 0.3 m in front of the eyes' yaw axes (x = 0.0555 at the home posture). -->
  <object name="near_midline" shape="sphere" radius="0.01" xyz="0.3555 0 0.9685" rpy="0 0 0"
          mass="0" color="0.05 0.1 0.9 1" static="true"/>
  <plugins>
    <plugin name="icub_control" rate="100"><param name="home_time" value="0.1"/></plugin>
    <plugin name="camera_osmesa" instance="camera" rate="30"></plugin>
    <plugin name="camera_probe" instance="probe" rate="100">
      <param name="target" value="near_red"/>
      <param name="channel" value="0"/>
      <param name="at" value="0.3"/>
    </plugin>
  </plugins>
</world>
