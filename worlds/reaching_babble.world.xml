<?xml version="1.0"?>
<!-- Motor babbling of the right arm, then training of the reaching network (thesis 6.3.1,
     Table 15). No table: the arm babbles in free space in front of the robot; the head looks
     down at where the hand goes, for the vision-based mode.
       cubsim run worlds/reaching_babble.world.xml --output out/babble_gt --report gt.json
       (vision-based babbling: worlds/reaching_babble_vision.world.xml)
     Writes babbling_<mode>.csv, reaching_rmse.png (Figure 41), reaching_joints.png (Figure 42)
     and reaching_right.model into the output folder. -->
<world name="reaching_babble" seed="5" gravity="0 0 -9.81" ground="true" duration="100000">
  <physics plugin="physics_ode" step="0.001" substeps="1" solver="quickstep" iterations="50"
           erp="0.2" cfm="1e-5" mu="0.8" bounce="0.0"/>
  <light position="1.5 -1.0 2.5" color="1 1 1" directional="false"/>
  <robot name="icub" urdf="../robots/icub.urdf" xyz="0 0 0.61" rpy="0 0 0" base="fixed"
         joints="neck_pitch=-0.6 eyes_tilt=-0.3 r_shoulder_pitch=-0.5236 r_shoulder_roll=0.5236 r_elbow=0.7854 l_shoulder_pitch=-0.5236 l_shoulder_roll=0.5236 l_elbow=0.7854"/>
  <plugins>
    <plugin name="icub_control" rate="100">
      <param name="robot" value="icub"/>
      <param name="home_head" value="-34.4 0 0 -17.2 0 0"/>
      <param name="command_clients" value="reaching grasping"/>
    </plugin>
    <plugin name="reaching_babble" instance="babble" rate="100">
      <param name="arm" value="right"/>
      <param name="mode" value="ground_truth"/>
      <param name="postures" value="5000"/>
    </plugin>
  </plugins>
</world>
