<?xml version="1.0"?>
<!-- Vision against the simulator's truth (plugins/vision, docs/vision.md). vision_eval lays out
     300 random scenes of 1-5 of the objects below (cubes, balls, cans; red, green, blue, yellow;
     3-8 cm) on the table with place_body, the unused ones parked behind the robot; the vision
     plugin finds them in the eye images; vision_eval compares its output with the truth (count,
     3-D centre, colour, sphere or cube) and, every tenth scene, times the gaze on one named
     object. Metrics under metrics.vision_eval; the run stops when the scenes are done. -->
<world name="vision_eval" seed="1" gravity="0 0 -9.81" ground="true" duration="400">
  <physics plugin="physics_ode" step="0.002" substeps="1" solver="quickstep" iterations="30"
           erp="0.2" cfm="1e-5" mu="0.8" bounce="0.0"/>
  <light position="1.5 -1.0 2.5" color="1 1 1" directional="false"/>
  <robot name="icub" urdf="../robots/icub.urdf" xyz="0 0 0.61" rpy="0 0 0" base="fixed"/>

  <object name="table" shape="box" size="0.6 1.0 0.05" xyz="0.45 0 0.525" rpy="0 0 0" mass="0"
          color="0.6 0.4 0.2 1" static="true"/>
  <object name="red_cube_3" shape="box" size="0.03 0.03 0.03" xyz="-1.0 -1.2 0.1"
          mass="0" color="0.9 0.1 0.1 1" static="true"/>
  <object name="red_cube_6" shape="box" size="0.06 0.06 0.06" xyz="-1.0 -1.1 0.1"
          mass="0" color="0.9 0.1 0.1 1" static="true"/>
  <object name="red_ball_4" shape="sphere" radius="0.02" xyz="-1.0 -1.0 0.1"
          mass="0" color="0.9 0.1 0.1 1" static="true"/>
  <object name="red_ball_7" shape="sphere" radius="0.035" xyz="-1.0 -0.9 0.1"
          mass="0" color="0.9 0.1 0.1 1" static="true"/>
  <object name="red_can_5" shape="cylinder" radius="0.025" length="0.05" xyz="-1.0 -0.8 0.1"
          mass="0" color="0.9 0.1 0.1 1" static="true"/>
  <object name="red_can_8" shape="cylinder" radius="0.04" length="0.08" xyz="-1.0 -0.7 0.1"
          mass="0" color="0.9 0.1 0.1 1" static="true"/>
  <object name="green_cube_4" shape="box" size="0.04 0.04 0.04" xyz="-1.0 -0.6 0.1"
          mass="0" color="0.1 0.8 0.2 1" static="true"/>
  <object name="green_cube_7" shape="box" size="0.07 0.07 0.07" xyz="-1.0 -0.5 0.1"
          mass="0" color="0.1 0.8 0.2 1" static="true"/>
  <object name="green_ball_5" shape="sphere" radius="0.025" xyz="-1.0 -0.4 0.1"
          mass="0" color="0.1 0.8 0.2 1" static="true"/>
  <object name="green_ball_8" shape="sphere" radius="0.04" xyz="-1.0 -0.3 0.1"
          mass="0" color="0.1 0.8 0.2 1" static="true"/>
  <object name="green_can_3" shape="cylinder" radius="0.015" length="0.03" xyz="-1.0 -0.2 0.1"
          mass="0" color="0.1 0.8 0.2 1" static="true"/>
  <object name="green_can_6" shape="cylinder" radius="0.03" length="0.06" xyz="-1.0 -0.1 0.1"
          mass="0" color="0.1 0.8 0.2 1" static="true"/>
  <object name="blue_cube_5" shape="box" size="0.05 0.05 0.05" xyz="-1.0 0.0 0.1"
          mass="0" color="0.1 0.2 0.9 1" static="true"/>
  <object name="blue_cube_8" shape="box" size="0.08 0.08 0.08" xyz="-1.0 0.1 0.1"
          mass="0" color="0.1 0.2 0.9 1" static="true"/>
  <object name="blue_ball_3" shape="sphere" radius="0.015" xyz="-1.0 0.2 0.1"
          mass="0" color="0.1 0.2 0.9 1" static="true"/>
  <object name="blue_ball_6" shape="sphere" radius="0.03" xyz="-1.0 0.3 0.1"
          mass="0" color="0.1 0.2 0.9 1" static="true"/>
  <object name="blue_can_4" shape="cylinder" radius="0.02" length="0.04" xyz="-1.0 0.4 0.1"
          mass="0" color="0.1 0.2 0.9 1" static="true"/>
  <object name="blue_can_7" shape="cylinder" radius="0.035" length="0.07" xyz="-1.0 0.5 0.1"
          mass="0" color="0.1 0.2 0.9 1" static="true"/>
  <object name="yellow_cube_3" shape="box" size="0.03 0.03 0.03" xyz="-1.0 0.6 0.1"
          mass="0" color="0.9 0.85 0.1 1" static="true"/>
  <object name="yellow_cube_6" shape="box" size="0.06 0.06 0.06" xyz="-1.0 0.7 0.1"
          mass="0" color="0.9 0.85 0.1 1" static="true"/>
  <object name="yellow_ball_4" shape="sphere" radius="0.02" xyz="-1.0 0.8 0.1"
          mass="0" color="0.9 0.85 0.1 1" static="true"/>
  <object name="yellow_ball_7" shape="sphere" radius="0.035" xyz="-1.0 0.9 0.1"
          mass="0" color="0.9 0.85 0.1 1" static="true"/>
  <object name="yellow_can_5" shape="cylinder" radius="0.025" length="0.05" xyz="-1.0 1.0 0.1"
          mass="0" color="0.9 0.85 0.1 1" static="true"/>
  <object name="yellow_can_8" shape="cylinder" radius="0.04" length="0.08" xyz="-1.0 1.1 0.1"
          mass="0" color="0.9 0.85 0.1 1" static="true"/>

  <plugins>
    <plugin name="camera_osmesa" instance="camera" rate="30"/>
    <!-- The arms hang down: swinging to the usual home posture, the hands would catch under the
         table top and pull the torso over it. -->
    <plugin name="icub_control" instance="control" rate="100">
      <param name="robot" value="icub"/>
      <param name="home_left_arm" value="0 10 0 0 0 0 0 0 0 0 0 0 0 0 0 0"/>
      <param name="home_right_arm" value="0 10 0 0 0 0 0 0 0 0 0 0 0 0 0 0"/>
    </plugin>
    <plugin name="vision" instance="vision" rate="30">
      <param name="robot" value="icub"/>
      <param name="attend" value="none"/>
    </plugin>
    <plugin name="vision_eval" instance="vision_eval" rate="30">
      <param name="objects" value="red_cube_3 red_cube_6 red_ball_4 red_ball_7 red_can_5 red_can_8
                        green_cube_4 green_cube_7 green_ball_5 green_ball_8 green_can_3
                        green_can_6 blue_cube_5 blue_cube_8 blue_ball_3 blue_ball_6 blue_can_4
                        blue_can_7 yellow_cube_3 yellow_cube_6 yellow_ball_4 yellow_ball_7
                        yellow_can_5 yellow_can_8"/>
      <param name="scenes" value="300"/>
      <param name="gaze_every" value="10"/>
    </plugin>
  </plugins>
</world>
