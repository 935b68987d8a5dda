<?xml version="1.0"?>
<!-- Vision-based motor babbling of the right arm (thesis 6.3.1): after each posture the
     hand point is found in the left eye by template matching and its depth by stereo (the
     hand's own patch found again in the right eye); the simulator's truth is kept beside it
     for comparison only. The eyes converge by 10 degrees so that both see the babbled
     workspace. The hand point is the grasp's (plugins/reaching/README.md), as in
     reaching_babble.world.xml, so either model can drive the grasp.
     First cut the hand templates (once; they ship in models/reaching_hand_templates/):
       cubsim run worlds/reaching_babble_vision.world.xml --set babble.mode=templates \
         --set babble.postures=100 --set babble.template_dir=models/reaching_hand_templates
     then babble and train:
       cubsim run worlds/reaching_babble_vision.world.xml --output out/babble_vision
     Writes babbling_vision.csv, reaching_rmse.png, reaching_joints.png, reaching_right.model. -->
<world name="reaching_babble_vision" seed="5" gravity="0 0 -9.81" ground="true" duration="100000">
  <physics plugin="physics_ode" step="0.001" substeps="1" solver="quickstep" iterations="50"
           erp="0.2" cfm="1e-5" mu="0.8" bounce="0.0"/>
  <light position="1.5 -1.0 2.5" color="1 1 1" directional="false"/>
  <robot name="icub" urdf="../robots/icub.urdf" xyz="0 0 0.61" rpy="0 0 0" base="fixed"
         joints="neck_pitch=-0.6 eyes_tilt=-0.3 r_shoulder_pitch=-0.5236 r_shoulder_roll=0.5236 r_elbow=0.7854 l_shoulder_pitch=-0.5236 l_shoulder_roll=0.5236 l_elbow=0.7854"/>
  <plugins>
    <plugin name="icub_control" rate="100">
      <param name="robot" value="icub"/>
      <param name="home_head" value="-40 0 -30 -20 0 10"/>
      <param name="command_clients" value="reaching grasping"/>
    </plugin>
    <!-- The eyes render at 50 Hz; babbling uses the first frame after the arm has settled. -->
    <plugin name="camera_osmesa" instance="camera" rate="50"/>
    <plugin name="reaching_babble" instance="babble" rate="100">
      <param name="arm" value="right"/>
      <param name="mode" value="vision"/>
      <param name="postures" value="5000"/>
      <param name="templates" value="models/reaching_hand_templates"/>
    </plugin>
  </plugins>
</world>
