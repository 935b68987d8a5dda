<?xml version="1.0"?>
<!-- The enactive scene as vision sees it (worlds/enactive.world.xml: the same robot pose, head
     home, objects and vision colour classes): vision_eval measures the world's own layout
     (scenes = 0): each object seen with its colour, and of each colour the ball rounder than the
     cube (the task sequencer's rule). Metrics under metrics.vision_eval. -->
<world name="enactive_scene" seed="1" gravity="0 0 -9.81" ground="true" duration="6">
  <physics plugin="physics_ode" step="0.002" substeps="1" solver="quickstep" iterations="50"
           erp="0.2" cfm="1e-5" mu="0.8" bounce="0.0"/>
  <light position="1.5 -1.0 2.5" color="1 1 1" directional="false"/>
  <robot name="icub" urdf="../../../robots/icub.urdf" xyz="0 0 0.61" rpy="0 0 0" base="fixed"
         joints="neck_pitch=-0.663 neck_yaw=-0.314 eyes_tilt=-0.384 r_shoulder_pitch=-0.5236 r_shoulder_roll=0.5236 r_elbow=0.7854 l_shoulder_pitch=-0.5236 l_shoulder_roll=0.5236 l_elbow=0.7854"/>

  <object name="table" shape="box" size="0.6 1.0 0.05" xyz="0.45 0 0.525" mass="0"
          color="0.6 0.4 0.2 1" static="true"/>

  <!-- Table 20: the seven objects. Cubes 4 cm, balls 3 cm in radius. -->
  <object name="blue_ball" shape="sphere" radius="0.028" xyz="0.34 -0.03 0.578" mass="0.04"
          color="0.1 0.2 0.9 1" mu="1.0"/>
  <object name="red_ball" shape="sphere" radius="0.028" xyz="0.26 0.05 0.578" mass="0.04"
          color="0.9 0.1 0.1 1" mu="1.0"/>
  <object name="green_ball" shape="sphere" radius="0.028" xyz="0.36 0.06 0.578" mass="0.04"
          color="0.1 0.8 0.2 1" mu="1.0"/>
  <object name="blue_cube" shape="box" size="0.04 0.04 0.04" xyz="0.24 -0.09 0.57" mass="0.04"
          color="0.1 0.2 0.9 1" mu="1.0"/>
  <object name="red_cube" shape="box" size="0.04 0.04 0.04" xyz="0.29 -0.09 0.57" mass="0.04"
          color="0.9 0.1 0.1 1" mu="1.0"/>
  <object name="green_cube" shape="box" size="0.04 0.04 0.04" xyz="0.27 -0.03 0.57" mass="0.04"
          color="0.1 0.8 0.2 1" mu="1.0"/>
  <!-- The teddy bear (yellow, so that vision can track it): body, head and ears. -->
  <object name="teddy_bear" xyz="0.42 0.03 0.58" mass="0.05" color="0.95 0.8 0.1 1" mu="1.0">
    <geom shape="sphere" radius="0.028"/>
    <geom shape="sphere" radius="0.02" xyz="0 0 0.042"/>
    <geom shape="sphere" radius="0.008" xyz="0 0.015 0.058"/>
    <geom shape="sphere" radius="0.008" xyz="0 -0.015 0.058"/>
  </object>

  <!-- The basket (magenta, its own colour class in vision), on the robot's right: a floor and four
       walls, 14 cm square inside, 6 cm high. Its frame is the floor's centre. -->
  <object name="basket" xyz="0.32 -0.21 0.555" mass="0" static="true" color="0.8 0.1 0.8 1">
    <geom shape="box" size="0.16 0.16 0.01"/>
    <geom shape="box" size="0.01 0.16 0.06" xyz="-0.075 0 0.025"/>
    <geom shape="box" size="0.01 0.16 0.06" xyz="0.075 0 0.025"/>
    <geom shape="box" size="0.14 0.01 0.06" xyz="0 0.075 0.025"/>
    <geom shape="box" size="0.14 0.01 0.06" xyz="0 -0.075 0.025"/>
  </object>

  <plugins>
    <plugin name="icub_control" rate="100">
      <param name="home_head" value="-38 0 -18 -22 0 0"/>
    </plugin>
    <plugin name="camera_osmesa" instance="camera" rate="20"/>
    <plugin name="vision" rate="20">
      <param name="colours" value="red yellow green blue magenta"/>
      <param name="colour_red" value="345 12 0.5 1 0.15 1"/>
      <param name="colour_yellow" value="45 70 0.5 1 0.15 1"/>
      <param name="colour_green" value="90 160 0.45 1 0.12 1"/>
      <param name="colour_blue" value="200 250 0.5 1 0.12 1"/>
      <param name="colour_magenta" value="280 325 0.45 1 0.15 1"/>
      <param name="attend" value="none"/>
      <param name="gaze_home" value="-38 0 -18 -22 0 0"/>
    </plugin>
    <plugin name="vision_eval" rate="20">
      <param name="objects" value="blue_ball red_ball green_ball blue_cube red_cube green_cube
                                   teddy_bear basket"/>
      <param name="scenes" value="0"/>
      <param name="start" value="2.5"/>
      <param name="fixed_frames" value="20"/>
      <param name="gate_px" value="25"/>
      <param name="colours" value="red yellow green blue magenta"/>
      <param name="colour_ranges" value="red yellow green blue magenta"/>
      <param name="colour_red" value="345 12 0.5 1 0.15 1"/>
      <param name="colour_yellow" value="45 70 0.5 1 0.15 1"/>
      <param name="colour_green" value="90 160 0.45 1 0.12 1"/>
      <param name="colour_blue" value="200 250 0.5 1 0.12 1"/>
      <param name="colour_magenta" value="280 325 0.45 1 0.15 1"/>
    </plugin>
  </plugins>
</world>
