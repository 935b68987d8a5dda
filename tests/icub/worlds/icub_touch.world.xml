<?xml version="1.0"?>
<!-- Test world: icub_probe runs its "touch" scenario on the iCub under icub_control. The box
     sits under the left fingertips: at home they are 11 cm above its top; pitching the torso
     25 deg brings the middle, ring and little fingertips 0.5-2.4 cm below it (forward kinematics
     of robots/icub.urdf, plugins/pick_and_place/plan_postures.py). The arms start at home, so
     that the hands do not sweep through the box while icub_control homes them. -->
<world name="icub_touch" seed="1" gravity="0 0 -9.81" ground="true">
  <physics plugin="physics_ode" step="0.001" position_gains="20 50 0" substeps="1" solver="quickstep" iterations="50"
           erp="0.2" cfm="1e-5" mu="0.8" bounce="0.0"/>
  <robot name="icub" urdf="../../../robots/icub.urdf" xyz="0 0 0.61" rpy="0 0 0" base="fixed"
         joints="l_shoulder_pitch=-0.5236 l_shoulder_roll=0.5236 l_elbow=0.7854 l_thumb_oppose=0.1746 r_shoulder_pitch=-0.5236 r_shoulder_roll=0.5236 r_elbow=0.7854 r_thumb_oppose=0.1746"/>
  <object name="touch_box" shape="box" size="0.12 0.10 0.06" xyz="0.305 0.285 0.48" rpy="0 0 0" mass="0" color="0.2 0.6 0.9 1" static="true"/>
  <plugins>
    <plugin name="icub_control" rate="100"></plugin>
    <plugin name="icub_probe" rate="100"><param name="scenario" value="touch"/></plugin>
  </plugins>
</world>
