<?xml version="1.0"?>
<!-- Grasping evaluation in the pose the reach delivers: as grasping_eval.world.xml (ten positions
     per object, held 250 ticks = success, then the carry test), with the arm where reaching
     leaves it on a cube on the table (palm tilted 23 degrees, the pose of grasping_train's table
     attempts) instead of palm straight down. Reports under metrics.grasping_eval_reached:
     attempts_trained and, per object, success_rate, carry_success_rate, mean_held_steps. -->
<world name="grasping_eval_reached" seed="1" gravity="0 0 -9.81" ground="true" duration="900">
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

  <plugins>
    <plugin name="icub_control" rate="100">
      <param name="robot" value="icub"/>
      <param name="command_clients" value="reaching grasping experiment"/>
      <!-- The arm as reaching leaves it on a cube on the table (as in grasping_train): palm
           tilted 23 degrees from facing down. -->
      <param name="home_right_arm" value="-12.4 37.5 28.5 67.7 43.9 -0.2 0 0 10 0 0 0 0 0 0 0"/>
    </plugin>
    <plugin name="grasping" rate="100">
      <param name="hand" value="right"/>
      <param name="model" value="models/grasping_right.model"/>
      <param name="learn" value="false"/>
    </plugin>
    <plugin name="grasp_experiment" instance="grasping_eval_reached" rate="100">
      <param name="mode" value="eval"/>
      <param name="objects" value="cube ball teddy box"/>
      <param name="repeats" value="1"/>
      <!-- Ten positions: the nominal place, 5 mm across and along the palm either way, and the
           four diagonals 3.5 mm out, and 2.5 mm towards the fingertips. -->
      <param name="offsets" value="0 0  0.005 0  -0.005 0  0 0.005  0 -0.005
                                   0.0035 0.0035  -0.0035 0.0035  0.0035 -0.0035
                                   -0.0035 -0.0035  0 0.0025"/>
      <param name="carry_client" value="experiment"/>
      <param name="lying_objects" value="teddy"/>
    </plugin>
  </plugins>
</world>
