<?xml version="1.0"?>
<!-- The thesis's dynamic analysis (section 5.1.4): the iCub, fixed at the hip, approaches a
     1.2 kg cube of 10 cm on a table, holds it between its palms, lifts it, carries it (trunk
     yaw and roll), puts it down, lets go and returns home: 44.3 s of linear joint motions
     sampled every 10 ms. pick_and_place records the actuating torques and writes torques.csv,
     torques_trunk_arm.png (Figure 25) and torques_wrist.png (Figure 26) into the output folder.
     The grasp postures come from plugins/pick_and_place/plan_postures.py. -->
<world name="pick_and_place" seed="1" gravity="0 0 -9.81" ground="true" duration="47.5">
  <!-- freeze: the base and the legs never move here; as static geometry they cost the solver
       nothing (docs/performance.md). self_collide: the hands and forearms touch the torso and legs
       (cylinder pairs never collide in this ODE build: fingers against legs do not). -->
  <physics plugin="physics_ode" step="0.001" position_gains="20 50 0"
           freeze="icub/world_fixed icub/*_hip_* icub/*_knee icub/*_ankle_*"
           self_collide="icub/l_hand icub/r_hand icub/l_forearm icub/r_forearm icub/l_thumb_* icub/r_thumb_* icub/l_index_* icub/r_index_* icub/l_middle_* icub/r_middle_* icub/l_ring_* icub/r_ring_* icub/l_little_* icub/r_little_*
                         | icub/root_link icub/torso_* icub/chest icub/*_hip_* icub/*_upper_leg icub/*_lower_leg icub/*_ankle_1 icub/*_foot" substeps="1" solver="quickstep" iterations="80"
           erp="0.2" cfm="1e-5" mu="0.9" bounce="0.0"/>
  <light position="1.5 -1.0 2.5" color="1 1 1" directional="false"/>
  <!-- The arms start at home: from the URDF's zero posture (arms hanging) the homing move
       swings the hands forward under the table top, where they stay stuck. -->
  <robot name="icub" urdf="../robots/icub.urdf" xyz="0 0 0.61" rpy="0 0 0" base="fixed"
         joints="l_shoulder_pitch=-0.5236 l_shoulder_roll=0.5236 l_elbow=0.7854 l_thumb_oppose=0.17454
                 r_shoulder_pitch=-0.5236 r_shoulder_roll=0.5236 r_elbow=0.7854 r_thumb_oppose=0.17454"/>

  <!-- Table top at 0.565 m; the cube's side faces sit where the palms' touch pads land in the
       grasp posture (x 0.19 m, 5 cm either side of the midline, 0.615 m high). -->
  <object name="table" shape="box" size="0.30 0.60 0.05" xyz="0.27 0 0.54" rpy="0 0 0" mass="0"
          color="0.6 0.4 0.2 1" static="true"/>
  <object name="cube" shape="box" size="0.1 0.1 0.1" xyz="0.19 0 0.615" rpy="0 0 0" mass="1.2"
          color="0.1 0.2 0.9 1" static="false"/>

  <plugins>
    <!-- time phase | torso pitch roll yaw | arm: shoulder pitch roll yaw, elbow, wrist
         pronosupination pitch yaw (degrees; both arms alike, mirrored) -->
    <plugin name="pick_and_place" rate="100">
      <param name="robot" value="icub"/>
      <param name="object" value="cube"/>
      <param name="arm" value="left"/>
      <param name="key_0" value=" 2.5 home        0  0   0  -30 30  0 45 0 0 0"/>
      <param name="key_1" value="10.5 approach    0  0   0  -20  0  0 80 0 0 0"/>
      <param name="key_2" value="19.5 approach   10  0   0   -9  0  0 80 0 0 0"/>
      <param name="key_3" value="22.5 grasp      10  0   0   -9  0 19 80 0 0 0"/>
      <param name="key_4" value="24.5 lift        0  0   0  -25  0 19 80 0 0 0"/>
      <param name="key_5" value="27.5 manipulate  0  0  20  -25  0 19 80 0 0 0"/>
      <param name="key_6" value="31.5 manipulate  0 10 -20  -25  0 19 80 0 0 0"/>
      <param name="key_7" value="34.5 manipulate  0  0   0  -25  0 19 80 0 0 0"/>
      <param name="key_8" value="36.5 place      10  0   0   -9  0 19 80 0 0 0"/>
      <param name="key_9" value="37.5 release    10  0   0   -9  0  0 80 0 0 0"/>
      <param name="key_10" value="40.5 retreat    0  0   0  -20  0  0 80 0 0 0"/>
      <param name="key_11" value="46.8 home        0  0   0  -30 30  0 45 0 0 0"/>
    </plugin>
    <plugin name="icub_control" rate="100">
      <param name="robot" value="icub"/>
    </plugin>
  </plugins>
</world>
