<?xml version="1.0"?>
<!-- Boxes, spheres and cylinders of several colours dropped onto a static table. The
     cylinders are kept apart: Debian's ODE has no cylinder-cylinder collider. -->
<world name="falling_objects" seed="7" gravity="0 0 -9.81" ground="true">
  <physics plugin="physics_ode" step="0.001" substeps="1" solver="quickstep" iterations="50"
           erp="0.2" cfm="1e-5" mu="0.8" bounce="0.0"/>
  <light position="2 -2 4" color="1 1 1" directional="false"/>

  <object name="table" shape="box" size="1.0 0.8 0.05" xyz="0 0 0.7" rpy="0 0 0" mass="0"
          color="0.55 0.35 0.2 1" static="true"/>
  <object name="table_leg" shape="box" size="0.1 0.1 0.675" xyz="0 0 0.3375" rpy="0 0 0"
          mass="0" color="0.45 0.3 0.15 1" static="true"/>

  <object name="red_box" shape="box" size="0.1 0.1 0.1" xyz="-0.25 -0.15 1.0" rpy="0 0 0"
          mass="0.2" color="1 0 0 1" static="false" mu="0.5" bounce="0.1"/>
  <object name="blue_box" shape="box" size="0.08 0.08 0.08" xyz="-0.25 -0.15 1.3"
          rpy="0.3 0.2 0.1" mass="0.15" color="0 0 1 1" static="false"/>
  <object name="green_box" shape="box" size="0.12 0.06 0.06" xyz="0.2 0.2 1.1" rpy="0 0 0.7"
          mass="0.1" color="0 1 0 1" static="false"/>
  <object name="yellow_ball" shape="sphere" radius="0.04" xyz="0.05 -0.05 1.2" rpy="0 0 0"
          mass="0.05" color="1 1 0 1" static="false" bounce="0.5"/>
  <object name="white_ball" shape="sphere" radius="0.05" xyz="0.3 -0.2 1.4" rpy="0 0 0"
          mass="0.1" color="1 1 1 1" static="false"/>
  <object name="orange_can" shape="cylinder" radius="0.03" length="0.12" xyz="-0.3 0.25 1.0"
          rpy="0 0 0" mass="0.1" color="1 0.5 0 1" static="false"/>
  <object name="purple_can" shape="cylinder" radius="0.04" length="0.08" xyz="0.35 0.05 1.2"
          rpy="1.2 0 0" mass="0.12" color="0.6 0.2 0.8 1" static="false"/>
  <object name="cyan_box" shape="box" size="0.05 0.05 0.05" xyz="0.6 0.0 1.0" rpy="0 0 0"
          mass="0.05" color="0 1 1 1" static="false"/>
</world>
