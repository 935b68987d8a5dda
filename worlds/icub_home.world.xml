<?xml version="1.0"?>
<!-- The iCub fixed at the hip, holding its home posture in front of a table with a few
     objects on it, and looking at them through its eye cameras. Table top at 0.55 m; the hands
     rest a few centimetres above it. -->
<world name="icub_home" seed="1" gravity="0 0 -9.81" ground="true">
  <!-- position_gains: the integral (ki 50, acting within 3 deg of the target) removes the
       slow sag of the torso under the upper body's weight that QuickStep leaves (0.63 deg in 15 s
       with ki 1; docs/icub.md). -->
  <!-- freeze: the base and the legs never move here; as static geometry they cost the solver
       nothing (docs/performance.md). self_collide: the hands and forearms touch the torso and legs
       (cylinder pairs never collide in this ODE build: fingers against legs do not). -->
  <physics plugin="physics_ode" step="0.001" position_gains="20 50 0"
           freeze="icub/world_fixed icub/*_hip_* icub/*_knee icub/*_ankle_*"
           self_collide="icub/l_hand icub/r_hand icub/l_forearm icub/r_forearm icub/l_thumb_* icub/r_thumb_* icub/l_index_* icub/r_index_* icub/l_middle_* icub/r_middle_* icub/l_ring_* icub/r_ring_* icub/l_little_* icub/r_little_*
                         | icub/root_link icub/torso_* icub/chest icub/*_hip_* icub/*_upper_leg icub/*_lower_leg icub/*_ankle_1 icub/*_foot" substeps="1" solver="quickstep" iterations="50"
           erp="0.2" cfm="1e-5" mu="0.8" bounce="0.0"/>
  <light position="1.5 -1.0 2.5" color="1 1 1" directional="false"/>
  <!-- The head starts, and stays, pitched down at the table: neck pitch -34.4 deg, eye tilt -17.2 deg. -->
  <!-- The arms start at home too: from the URDF's zero posture (arms hanging) the homing move
       swings the hands forward past the table's edge. -->
  <robot name="icub" urdf="../robots/icub.urdf" xyz="0 0 0.61" rpy="0 0 0" base="fixed"
         joints="neck_pitch=-0.6 eyes_tilt=-0.3
                 l_shoulder_pitch=-0.5236 l_shoulder_roll=0.5236 l_elbow=0.7854 l_thumb_oppose=0.17454
                 r_shoulder_pitch=-0.5236 r_shoulder_roll=0.5236 r_elbow=0.7854 r_thumb_oppose=0.17454"/>

  <object name="table" shape="box" size="0.6 1.0 0.05" xyz="0.45 0 0.525" rpy="0 0 0" mass="0"
          color="0.6 0.4 0.2 1" static="true"/>
  <object name="red_cube" shape="box" size="0.04 0.04 0.04" xyz="0.32 0.08 0.571" rpy="0 0 0"
          mass="0.05" color="0.9 0.1 0.1 1" static="false"/>
  <object name="blue_ball" shape="sphere" radius="0.03" xyz="0.36 -0.1 0.581" rpy="0 0 0"
          mass="0.05" color="0.1 0.2 0.9 1" static="false"/>
  <object name="green_can" shape="cylinder" radius="0.025" length="0.08" xyz="0.45 0.0 0.591"
          rpy="0 0 0" mass="0.08" color="0.1 0.8 0.2 1" static="false"/>

  <plugins>
    <plugin name="icub_control" rate="100">
      <param name="robot" value="icub"/>
      <param name="home_head" value="-34.4 0 0 -17.2 0 0"/>
    </plugin>
    <!-- Both eye cameras at 50 Hz: /icub/cam/left and /icub/cam/right (save them with --record). -->
    <plugin name="camera_osmesa" instance="camera" rate="50"/>
  </plugins>
</world>
