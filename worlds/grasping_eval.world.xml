<?xml version="1.0"?>
<!-- Grasping evaluation (thesis section 6.3.2.1, Figure 50): the trained network from
     models/grasping_right.model, without exploration or learning, grasps each object once at every
     of ten positions; an object held for 250 ticks (2.5 s) counts as a success, after which the arm
     lifts and swings it (30 deg/s) and brings it back: the carry test. Reports under
     metrics.grasping_eval: attempts_trained and, per object, success_rate, carry_success_rate,
     mean_held_steps. -->
<world name="grasping_eval" seed="1" gravity="0 0 -9.81" ground="true" duration="900">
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
      <!-- Palm down, fingers forward, palm centre near (0.28, -0.15, 0.80) m. -->
      <param name="home_right_arm" value="-69.5 29.4 39.1 62.0 37.7 -23.7 -16.1 0 10 0 0 0 0 0 0 0"/>
    </plugin>
    <plugin name="grasping" rate="100">
      <param name="hand" value="right"/>
      <param name="model" value="models/grasping_right.model"/>
      <param name="learn" value="false"/>
    </plugin>
    <plugin name="grasp_experiment" instance="grasping_eval" rate="100">
      <param name="mode" value="eval"/>
      <param name="objects" value="cube ball teddy box"/>
      <param name="repeats" value="1"/>
      <!-- Ten positions: the nominal place, 5 mm across and along the palm either way, and the
           four diagonals 3.5 mm out, and 2.5 mm towards the fingertips. -->
      <param name="offsets" value="0 0  0.005 0  -0.005 0  0 0.005  0 -0.005
                                   0.0035 0.0035  -0.0035 0.0035  0.0035 -0.0035
                                   -0.0035 -0.0035  0 0.0025"/>
      <param name="carry_client" value="experiment"/>
      <!-- The teddy bear lies on its back across the palm, its body against it (as trained). -->
      <param name="lying_objects" value="teddy"/>
    </plugin>
  </plugins>
</world>
