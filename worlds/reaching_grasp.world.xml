<?xml version="1.0"?>
<!-- Reaching and grasping on the table: a 4 cm cube, one place at a time within the right arm's
     reach; the reaching plugin puts the hand point on the cube's centre (from the simulator),
     the grasping network closes the hand, the arm lifts by lift_height and the judge checks from
     the truth that the cube rose with the hand; then the hand opens and the arm goes home.
       cubsim run worlds/reaching_grasp.world.xml --output out/reaching_grasp --report r.json
     Reports metrics.reaching_eval: lifted_rate, hand_error_median_m; writes reaching_eval.csv.
     The ball and the teddy bear (the enactive scene's other objects) are reached and lifted the
     same way with reaching_eval.object=ball or teddy. -->
<world name="reaching_grasp" seed="12" gravity="0 0 -9.81" ground="true" duration="600">
  <physics plugin="physics_ode" step="0.001" substeps="1" solver="quickstep" iterations="80"
           erp="0.2" cfm="1e-5" mu="1.0" bounce="0.0" soft_cfm="1e-4"
           rolling_friction="0.002"/>
  <light position="1.5 -1.0 2.5" color="1 1 1" directional="false"/>
  <robot name="icub" urdf="../robots/icub.urdf" xyz="0 0 0.61" rpy="0 0 0" base="fixed"
         joints="neck_pitch=-0.6 eyes_tilt=-0.3 r_shoulder_pitch=-0.5236 r_shoulder_roll=0.5236 r_elbow=0.7854 l_shoulder_pitch=-0.5236 l_shoulder_roll=0.5236 l_elbow=0.7854"/>
  <object name="table" shape="box" size="0.6 1.0 0.05" xyz="0.45 0 0.525" rpy="0 0 0" mass="0"
          color="0.6 0.4 0.2 1" static="true"/>
  <object name="cube" shape="box" size="0.04 0.04 0.04" xyz="0.22 -0.15 0.57" mass="0.04"
          color="0.1 0.2 0.9 1" mu="1.0"/>
  <!-- Parked on the floor behind the robot unless reaching_eval.object names them. -->
  <object name="ball" shape="sphere" radius="0.025" xyz="-0.5 0.3 0.025" mass="0.05"
          color="0.1 0.8 0.2 1"/>
  <object name="teddy" xyz="-0.5 -0.3 0.03" mass="0.05" color="0.6 0.4 0.2 1">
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
      <param name="command_clients" value="reaching grasping"/>
    </plugin>
    <plugin name="reaching" rate="100"/>
    <!-- The grasp that lifts objects from the table at the reached hand point (models/README.md). -->
    <plugin name="grasping" rate="100">
      <param name="model" value="models/grasping_right.model"/>
    </plugin>
    <plugin name="reaching_eval" rate="100">
      <param name="trials" value="10"/>
      <param name="object" value="cube"/>
      <param name="grasp" value="true"/>
      <param name="region_low" value="0.18 -0.19"/>
      <param name="region_high" value="0.24 -0.09"/>
    </plugin>
  </plugins>
</world>
