<?xml version="1.0"?>
<!-- Grounding speech in vision (thesis section 6.5.1, Table 18, Figure 63): three cubes of one
     size, blue, red and green, on the table. Nothing is looked at until a name is heard; then
     the microphone says "blue cube", "green cube" and "red cube" in turn (espeak-ng), and each
     time the robot turns its head and eyes to that cube. The experimenter plugin only listens
     here: it says from the simulator's truth whether each named cube was fixated. -->
<world name="grounding" seed="1" gravity="0 0 -9.81" ground="true" duration="20">
  <physics plugin="physics_ode" step="0.001" substeps="1" solver="quickstep" iterations="50"
           erp="0.2" cfm="1e-5" mu="0.8" bounce="0.0"/>
  <light position="1.5 -1.0 2.5" color="1 1 1" directional="false"/>
  <robot name="icub" urdf="../robots/icub.urdf" xyz="0 0 0.61" rpy="0 0 0" base="fixed"
         joints="neck_pitch=-0.6 eyes_tilt=-0.3"/>

  <object name="table" shape="box" size="0.6 1.0 0.05" xyz="0.45 0 0.525" mass="0"
          color="0.6 0.4 0.2 1" static="true"/>
  <object name="blue_cube" shape="box" size="0.045 0.045 0.045" xyz="0.33 -0.10 0.5725"
          mass="0.05" color="0.1 0.2 0.9 1"/>
  <object name="red_cube" shape="box" size="0.045 0.045 0.045" xyz="0.33 0.0 0.5725"
          mass="0.05" color="0.9 0.1 0.1 1"/>
  <object name="green_cube" shape="box" size="0.045 0.045 0.045" xyz="0.33 0.10 0.5725"
          mass="0.05" color="0.1 0.8 0.2 1"/>

  <plugins>
    <plugin name="icub_control" rate="100">
      <param name="home_head" value="-34.4 0 0 -17.2 0 0"/>
    </plugin>
    <plugin name="camera_osmesa" instance="camera" rate="20">
      <param name="wide_pose" value="1.3 -0.9 1.25 0 0.45 2.55"/>
      <param name="wide_size" value="480 360"/>
    </plugin>
    <plugin name="microphone" rate="100">
      <param name="say" value="2.0|en-gb+m3|blue cube; 8.0|en-gb+m3|green cube; 14.0|en-gb+m3|red cube"/>
    </plugin>
    <plugin name="enactive_eval" instance="experimenter" rate="100">
      <param name="speak" value="false"/>
      <param name="command" value="blue cube; green cube; red cube"/>
      <param name="objects" value="blue_cube red_cube green_cube"/>
      <param name="basket" value=""/>
    </plugin>
    <plugin name="vision" rate="20">
      <param name="attend" value="none"/>
      <param name="gaze_home" value="-34.4 0 0 -17.2 0 0"/>
    </plugin>
    <plugin name="speech" rate="100">
      <param name="model" value="models/commands.speech-model"/>
    </plugin>
    <plugin name="goal_selection" rate="100">
      <param name="model" value="models/goal_selection.model"/>
    </plugin>
    <plugin name="task_sequencer" rate="100">
      <param name="colours" value="red yellow green blue"/>
      <param name="basket_colour" value="yellow"/>
    </plugin>
  </plugins>
</world>
