<?xml version="1.0"?>
<!-- Grasping training (thesis section 6.3.2): attempt after attempt an object is put under the
     iCub's right palm, the grasping network closes the fingers, gravity is let act and the reward
     (ticks held, up to 250) trains the network by associative reward-penalty. The box, ball and
     teddy bear (lying on its back across the palm) and, in every other round, the cube are held
     under the palm-down hand over free space; in the other rounds the arm takes the pose the
     reach leaves on a cube on a table and the cube stands on a table top under the palm: one
     network for the grasp in the hand and the grasp after a reach. Writes attempts.csv,
     reward_per_attempt.png (Figure 48) and objects_used_grabbed_lost.png (Figure 49); saves
     models/grasping_right.model. -->
<world name="grasping_train" seed="2" gravity="0 0 -9.81" ground="true" duration="600">
  <physics plugin="physics_ode" step="0.001" substeps="1" solver="quickstep" iterations="80"
           erp="0.2" cfm="1e-5" mu="1.0" bounce="0.0" soft_cfm="1e-4"/>
  <light position="1.5 -1.0 2.5" color="1 1 1" directional="false"/>
  <robot name="icub" urdf="../robots/icub.urdf" xyz="0 0 0.61" rpy="0 0 0" base="fixed"/>

  <!-- Parked on the floor in front of the robot until their turn. -->
  <object name="box" shape="box" size="0.05 0.03 0.04" xyz="0.6 -0.6 0.02" mass="0.05"
          color="0.9 0.6 0.1 1"/>
  <object name="cube" shape="box" size="0.04 0.04 0.04" xyz="0.6 -0.4 0.02" mass="0.05"
          color="0.9 0.1 0.1 1"/>
  <object name="ball" shape="sphere" radius="0.025" xyz="0.6 -0.2 0.025" mass="0.05"
          color="0.1 0.2 0.9 1"/>

  <!-- The teddy bear: body, head, ears, arms and legs. Limbs are pairs of spheres (capsules
       in spirit): this ODE build does not collide cylinders with the cylinder fingers. -->
  <object name="teddy" xyz="0.6 0.0 0.03" mass="0.05" color="0.6 0.4 0.2 1">
    <geom shape="sphere" radius="0.02"/>
    <geom shape="sphere" radius="0.015" xyz="0 0 0.03"/>
    <geom shape="sphere" radius="0.006" xyz="0.011 0 0.042"/>
    <geom shape="sphere" radius="0.006" xyz="-0.011 0 0.042"/>
    <geom shape="sphere" radius="0.007" xyz="0.021 0 0.008"/>
    <geom shape="sphere" radius="0.006" xyz="0.027 0.004 0.0"/>
    <geom shape="sphere" radius="0.007" xyz="-0.021 0 0.008"/>
    <geom shape="sphere" radius="0.006" xyz="-0.027 0.004 0.0"/>
    <geom shape="sphere" radius="0.008" xyz="0.011 0.004 -0.02"/>
    <geom shape="sphere" radius="0.008" xyz="-0.011 0.004 -0.02"/>
  </object>

  <!-- The table top the cube stands on in its table attempts: held under it while the hand
       closes, parked here when gravity is let act. -->
  <object name="table_top" shape="box" size="0.2 0.2 0.02" xyz="0.6 0.5 0.01" mass="5"
          color="0.6 0.4 0.2 1"/>

  <plugins>
    <plugin name="icub_control" rate="100">
      <param name="robot" value="icub"/>
      <param name="command_clients" value="reaching grasping experiment"/>
      <!-- Palm down, fingers forward, palm centre near (0.28, -0.15, 0.80) m. -->
      <param name="home_right_arm" value="-69.5 29.4 39.1 62.0 37.7 -23.7 -16.1 0 10 0 0 0 0 0 0 0"/>
    </plugin>
    <plugin name="grasping" rate="100">
      <param name="hand" value="right"/>
      <param name="model" value="models/grasping_right.model"/>
      <param name="learn" value="true"/>
      <!-- Penalties a fifth of the default: drops at positions the closure does not yet hold
           would otherwise push it off the objects it holds (docs/grasping.md). -->
      <param name="penalty_factor" value="0.01"/>
    </plugin>
    <plugin name="grasp_experiment" instance="grasping_train" rate="100">
      <param name="mode" value="train"/>
      <param name="objects" value="cube ball teddy box"/>
      <param name="attempts" value="50"/>
      <!-- Ten training positions around the nominal place, 6 mm out along and across the palm
           and 3 mm out on the diagonals: apart from the centre, not the evaluation's. -->
      <param name="offsets" value="0 0  0.006 0  -0.006 0  0 0.006  0 -0.006
                                   0.003 0.003  -0.003 -0.003  0.003 -0.003  -0.003 0.003
                                   0 -0.0025"/>
      <param name="lying_objects" value="teddy"/>
      <!-- In rounds 1, 3, 5, ... the cube stands on the table top where the reach puts it: the
           arm as reaching leaves it on a cube on the table (the median of the reaches in
           worlds/reaching_grasp.world.xml, palm tilted 23 degrees from facing down), the cube's
           centre 2.5 cm further towards the fingertips and 2.7 cm out from the palm, within the
           reach's 7 mm error. -->
      <param name="support" value="table_top"/>
      <param name="support_objects" value="cube"/>
      <param name="support_every" value="2"/>
      <param name="support_arm" value="-12.4 37.5 28.5 67.7 43.9 -0.2 0"/>
      <param name="arm_client" value="experiment"/>
      <param name="support_gap" value="0.009"/>
      <param name="support_offsets" value="0.004 0.025  0.010 0.025  -0.002 0.025  0.004 0.031
                                           0.004 0.019  0.008 0.029  0 0.021  0.008 0.021
                                           0 0.029  0.004 0.027"/>
    </plugin>
  </plugins>
</world>
