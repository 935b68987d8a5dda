<?xml version="1.0"?>
<!-- The enactive cognition experiment (thesis section 6.5.2, Tables 20-21, Figure 68). On the
     table: a blue, red and green ball, a blue, red and green cube, a teddy bear (yellow) and a
     basket (magenta). The experimenter says "drop blue cube into basket" at t = 2 s; the robot
     looks at the blue cube, reaches and grasps it, lifts it, looks for the basket, reaches above
     it, lets go and returns home. Another of the 28 commands: the run option set with
     experimenter.command="grasp red ball" (see docs/enactive.md). The run option record DIR keeps
     the eye images and the wide view (a strip like Figure 68). -->
<world name="enactive" seed="1" gravity="0 0 -9.81" ground="true" duration="60">
  <!-- The grasping worlds' contact settings: the hand holds the objects it lifts. Only the head
       and the right arm move here: the base, legs, torso and left arm are frozen (they cost the
       solver nothing, and a still torso lets the reach land where it was learnt). The right
       hand's finger motors give 0.5 N m (effort_limits; the robot file's 3 N m squeezed a 50 g
       ball with 70-180 N), so a grasp is a soft problem QuickStep solves at a coarser step: ODE
       steps 2.5 ms (step 0.01, 4 substeps; the host ticks every 10 ms, the period of the fastest
       plugin), with erp, cfm and soft_cfm read as tuned at 1 ms (reference_step), so joints and
       contacts are as stiff as at 1 ms. The table grasp lifts as many cubes, balls and bears as
       at 1 ms with the file's efforts (10, 9, 9 of 10), 30 text episodes 30 of 30, for 2.6 x
       less physics CPU (docs/performance.md, "Seventh round: soft fingers"). With the file's
       3 N m a coarser step loses the balls ("Sixth round: the step"). A nudged ball rolls to a
       stop (rolling_friction). Objects at rest stay in the solver: with auto_disable the hand's
       closing on a resting ball differs (docs/performance.md). QuickStep's full iterations go where
       they matter: to the hand within 10 cm of an object (touch_margin), 60 of them over-relaxed
       by 1.6 (touched_sor_w); the arm in free space gets 20, objects on their own 10; the head,
       whose eyes vision measures from, is solved exactly by ODE's direct solver (direct_joints:
       cheaper than QuickStep on its 36 rows; docs/performance.md). -->
  <physics plugin="physics_ode" step="0.01" substeps="4" reference_step="0.001" solver="quickstep" iterations="60"
           touched_sor_w="1.6" untouched_iterations="20" object_iterations="10" touch_margin="0.1"
           direct_joints="icub/neck_* icub/eyes_* icub/*_eye_*"
           effort_limits="icub/r_index_*=0.5 icub/r_middle_*=0.5 icub/r_ring_*=0.5 icub/r_little_*=0.5 icub/r_thumb_*=0.5"
           erp="0.2" cfm="1e-5" mu="1.0" bounce="0.0" soft_cfm="1e-4" rolling_friction="0.002"
           freeze="icub/world_fixed icub/*_hip_* icub/*_knee icub/*_ankle_* icub/torso_* icub/l_shoulder_* icub/l_elbow icub/l_wrist_* icub/l_index_* icub/l_middle_* icub/l_ring_* icub/l_little_* icub/l_thumb_*"/>
  <light position="1.5 -1.0 2.5" color="1 1 1" directional="false"/>
  <robot name="icub" urdf="../robots/icub.urdf" xyz="0 0 0.61" rpy="0 0 0" base="fixed"
         joints="neck_pitch=-0.663 neck_yaw=-0.314 eyes_tilt=-0.384 r_shoulder_pitch=-0.5236 r_shoulder_roll=0.5236 r_elbow=0.7854 l_shoulder_pitch=-0.5236 l_shoulder_roll=0.5236 l_elbow=0.7854 l_thumb_oppose=0.178"/>

  <object name="table" shape="box" size="0.6 1.0 0.05" xyz="0.45 0 0.525" mass="0"
          color="0.6 0.4 0.2 1" static="true"/>

  <!-- Table 20: the seven objects. Cubes 4 cm, balls 3 cm in radius. The blue cube lies within
       the arm's learnt reach with nothing in the 12 cm in front of it (the basket's wall
       included), where the open fingers come down when the hand reaches it. -->
  <object name="blue_ball" shape="sphere" radius="0.028" xyz="0.42 -0.04 0.578" mass="0.04"
          color="0.1 0.2 0.9 1" mu="1.0"/>
  <object name="red_ball" shape="sphere" radius="0.028" xyz="0.22 0.08 0.578" mass="0.04"
          color="0.9 0.1 0.1 1" mu="1.0"/>
  <object name="green_ball" shape="sphere" radius="0.028" xyz="0.38 0.11 0.578" mass="0.04"
          color="0.1 0.8 0.2 1" mu="1.0"/>
  <object name="blue_cube" shape="box" size="0.04 0.04 0.04" xyz="0.21 -0.05 0.57" mass="0.04"
          color="0.1 0.2 0.9 1" mu="1.0"/>
  <object name="red_cube" shape="box" size="0.04 0.04 0.04" xyz="0.29 0.04 0.57" mass="0.04"
          color="0.9 0.1 0.1 1" mu="1.0"/>
  <object name="green_cube" shape="box" size="0.04 0.04 0.04" xyz="0.36 0.01 0.57" mass="0.04"
          color="0.1 0.8 0.2 1" mu="1.0"/>
  <!-- The teddy bear (yellow, so that vision can track it): body, head and ears. -->
  <object name="teddy_bear" xyz="0.47 0.05 0.58" mass="0.05" color="0.95 0.8 0.1 1" mu="1.0">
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
      <param name="command_clients" value="reaching grasping"/>
    </plugin>
    <!-- The eye cameras and a wide view from the front right (for watching, like Figure 68). The
         robot's own spheres and cylinders are coarser than the objects' (8 x 6 instead of
         16 x 10): vision measures only the objects, and the arm's triangles cost llvmpipe time
         (docs/performance.md, "Sixth round: cameras and vision"). -->
    <plugin name="camera_osmesa" instance="camera" rate="20">
      <param name="wide_pose" value="1.3 -0.9 1.25 0 0.45 2.55"/>
      <param name="wide_size" value="480 360"/>
      <param name="robot_slices" value="8"/>
      <param name="robot_stacks" value="6"/>
    </plugin>
    <!-- The experimenter says the command (espeak-ng, a voice the speech model never heard) and
         judges from the simulator's truth whether the blue cube ended in the basket. -->
    <plugin name="enactive_eval" instance="experimenter" rate="100">
      <param name="command" value="drop blue cube into basket"/>
      <param name="say_at" value="2.0"/>
      <!-- Whatever the command names is put here, within the arm's learnt reach (it changes
           places with the blue cube). -->
      <param name="reach_spot" value="0.21 -0.05"/>
    </plugin>
    <plugin name="vision" rate="20">
      <!-- Centres come from the blobs matched in both eyes; dense disparity would only add
           depth edges, which this scene does not need (a third of the CPU; docs/vision.md). -->
      <param name="dense_disparity" value="false"/>
      <param name="colours" value="red yellow green blue magenta"/>
      <param name="colour_red" value="345 12 0.5 1 0.15 1"/>
      <param name="colour_yellow" value="45 70 0.5 1 0.15 1"/>
      <param name="colour_green" value="90 160 0.45 1 0.12 1"/>
      <param name="colour_blue" value="200 250 0.5 1 0.12 1"/>
      <param name="colour_magenta" value="280 325 0.45 1 0.15 1"/>
      <param name="attend" value="none"/>
      <param name="gaze_home" value="-38 0 -18 -22 0 0"/>
    </plugin>
    <plugin name="speech" rate="100">
      <param name="model" value="models/commands.speech-model"/>
    </plugin>
    <plugin name="goal_selection" rate="100">
      <param name="model" value="models/goal_selection.model"/>
    </plugin>
    <plugin name="task_sequencer" rate="100">
      <param name="colours" value="red yellow green blue magenta"/>
      <param name="basket_colour" value="magenta"/>
      <param name="table_top" value="-0.06"/>
      <!-- Vision places the basket's centre 1 cm near and 1 cm left (the median of its
           sightings, 0.31 -0.20 against the truth 0.32 -0.21, here as in random layouts, since
           the torso is frozen). The release is aimed at the centre: 0.319 -0.208. -->
      <param name="basket_offset" value="0.01 -0.01 0.15"/>
    </plugin>
    <plugin name="reaching" rate="100"/>
    <!-- The grasp that lifts objects from the table at the reached hand point (models/README.md). -->
    <plugin name="grasping" rate="100">
      <param name="model" value="models/grasping_right.model"/>
    </plugin>
  </plugins>
</world>
