<?xml version="1.0"?>
<!-- Benchmark world: worlds/icub_home.world.xml with both eye cameras rendering at every
     physics step. -->
<world name="icub_cameras" seed="1" gravity="0 0 -9.81" ground="true">
  <physics plugin="physics_ode" step="0.001" substeps="1" solver="quickstep" iterations="50"
           erp="0.2" cfm="1e-5" mu="0.8" bounce="0.0"/>
  <light position="1.5 -1.0 2.5" color="1 1 1" directional="false"/>
  <robot name="icub" urdf="../../robots/icub.urdf" xyz="0 0 0.61" rpy="0 0 0" base="fixed"/>

  <object name="table" shape="box" size="0.6 1.0 0.05" xyz="0.45 0 0.525" rpy="0 0 0" mass="0"
          color="0.6 0.4 0.2 1" static="true"/>
  <object name="red_cube" shape="box" size="0.04 0.04 0.04" xyz="0.32 0.08 0.571" rpy="0 0 0"
          mass="0.05" color="0.9 0.1 0.1 1" static="false"/>
  <object name="blue_ball" shape="sphere" radius="0.03" xyz="0.36 -0.1 0.581" rpy="0 0 0"
          mass="0.05" color="0.1 0.2 0.9 1" static="false"/>
  <object name="green_can" shape="cylinder" radius="0.025" length="0.08" xyz="0.45 0.0 0.591"
          rpy="0 0 0" mass="0.08" color="0.1 0.8 0.2 1" static="false"/>

  <plugins>
    <!-- Nothing reads the eyes here: the benchmark measures the rendering itself. -->
    <plugin name="camera_osmesa" instance="camera" rate="0">
      <param name="render_unread" value="true"/>
    </plugin>
    <plugin name="icub_control" rate="100">
      <param name="robot" value="icub"/>
    </plugin>
  </plugins>
</world>
