<?xml version="1.0"?>
<!-- The reaching test with vision throughout: the network learnt from vision-based babbling
     (models/reaching_right_vision.model) and each target the object's centre as the vision
     plugin sees it (stereo depth, root frame), while its gaze keeps the object in view; the
     same 62 random objects as reaching_eval.world.xml.
       cubsim run worlds/reaching_eval_vision.world.xml --output out/reaching_eval_vision
     The ground-truth-babbled model with vision's targets: add
       --set reaching.model=models/reaching_right.model
       --set reaching_eval.model=models/reaching_right.model
       --set reaching_eval.test_samples=models/reaching_right_test.csv
       --set reaching_eval.babbling=ground_truth -->
<world name="reaching_eval_vision" seed="11" gravity="0 0 -9.81" ground="true" duration="2000">
  <physics plugin="physics_ode" step="0.001" substeps="1" solver="quickstep" iterations="50"
           erp="0.2" cfm="1e-5" mu="0.8" bounce="0.0"/>
  <light position="1.5 -1.0 2.5" color="1 1 1" directional="false"/>
  <robot name="icub" urdf="../robots/icub.urdf" xyz="0 0 0.61" rpy="0 0 0" base="fixed"
         joints="neck_pitch=-0.6 eyes_tilt=-0.3 r_shoulder_pitch=-0.5236 r_shoulder_roll=0.5236 r_elbow=0.7854 l_shoulder_pitch=-0.5236 l_shoulder_roll=0.5236 l_elbow=0.7854"/>
  <object name="table" shape="box" size="0.6 1.0 0.05" xyz="0.45 0 0.525" rpy="0 0 0" mass="0"
          color="0.6 0.4 0.2 1" static="true"/>
  <object name="target" shape="sphere" radius="0.02" xyz="0.25 -0.15 0.57" rpy="0 0 0"
          mass="0.03" color="0.9 0.1 0.1 1" static="false"/>
  <plugins>
    <plugin name="icub_control" rate="100">
      <param name="robot" value="icub"/>
      <param name="home_head" value="-34.4 0 0 -17.2 0 0"/>
      <param name="command_clients" value="reaching grasping"/>
    </plugin>
    <plugin name="camera_osmesa" instance="camera" rate="20"/>
    <plugin name="vision" rate="20">
      <param name="attend" value="red"/>
      <param name="gaze_home" value="-34.4 0 0 -17.2 0 0"/>
    </plugin>
    <plugin name="reaching" rate="100">
      <param name="arm" value="right"/>
      <param name="model" value="models/reaching_right_vision.model"/>
      <param name="ref_speed" value="60"/>
    </plugin>
    <plugin name="reaching_eval" rate="100">
      <param name="arm" value="right"/>
      <param name="trials" value="62"/>
      <param name="model" value="models/reaching_right_vision.model"/>
      <param name="test_samples" value="models/reaching_right_vision_test.csv"/>
      <param name="babbling" value="vision"/>
      <param name="target_source" value="vision"/>
      <param name="look_time" value="1.5"/>
    </plugin>
  </plugins>
</world>
