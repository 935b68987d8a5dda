<?xml version="1.0"?>
<!-- Vision against the simulator's truth (plugins/vision, docs/vision.md): five objects on the
     table; the vision plugin finds them in the eye images; vision_eval compares its output with
     the true positions, colours and shapes, then asks vision to attend the red cube and times
     the gaze. Metrics under metrics.eval. -->
<world name="vision_eval" seed="1" gravity="0 0 -9.81" ground="true" duration="4">
  <physics plugin="physics_ode" step="0.002" substeps="1" solver="quickstep" iterations="30"
           erp="0.2" cfm="1e-5" mu="0.8" bounce="0.0"/>
  <light position="1.5 -1.0 2.5" color="1 1 1" directional="false"/>
  <robot name="icub" urdf="../robots/icub.urdf" xyz="0 0 0.61" rpy="0 0 0" base="fixed"/>

  <object name="table" shape="box" size="0.6 1.0 0.05" xyz="0.45 0 0.525" rpy="0 0 0" mass="0"
          color="0.6 0.4 0.2 1" static="true"/>
  <object name="red_cube" shape="box" size="0.05 0.05 0.05" xyz="0.32 0.08 0.575" rpy="0 0 0.3"
          mass="0" color="0.9 0.1 0.1 1" static="true"/>
  <object name="blue_ball" shape="sphere" radius="0.03" xyz="0.36 -0.1 0.58" rpy="0 0 0"
          mass="0" color="0.1 0.2 0.9 1" static="true"/>
  <object name="green_can" shape="cylinder" radius="0.025" length="0.08" xyz="0.42 0.0 0.59"
          rpy="0 0 0" mass="0" color="0.1 0.8 0.2 1" static="true"/>
  <object name="yellow_ball" shape="sphere" radius="0.02" xyz="0.28 -0.02 0.57" rpy="0 0 0"
          mass="0" color="0.9 0.85 0.1 1" static="true"/>
  <object name="green_cube" shape="box" size="0.035 0.035 0.035" xyz="0.40 0.16 0.5675" rpy="0 0 -0.4"
          mass="0" color="0.1 0.8 0.2 1" static="true"/>

  <plugins>
    <plugin name="camera_osmesa" instance="camera" rate="30"/>
    <plugin name="icub_control" instance="control" rate="100">
      <param name="robot" value="icub"/>
    </plugin>
    <plugin name="vision" instance="vision" rate="30">
      <param name="robot" value="icub"/>
      <param name="attend" value="none"/>
    </plugin>
    <plugin name="vision_eval" instance="eval" rate="30">
      <param name="objects" value="red_cube blue_ball green_can yellow_ball green_cube"/>
      <param name="settle" value="1.2"/>
      <param name="gaze_start" value="2.0"/>
      <param name="gaze_target" value="red_cube"/>
    </plugin>
  </plugins>
</world>
