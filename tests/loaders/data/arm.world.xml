<world name="arm_on_table" seed="42" gravity="0 0 -9.8" ground="true">
  <physics plugin="physics_ode" step="0.002" substeps="2" solver="quickstep" mu="0.8">
    <param name="iterations" value="40"/>
  </physics>
  <light position="1 2 3" color="0.5 0.5 0.5" directional="true"/>
  <robot name="left" urdf="two_link_arm.urdf" xyz="1 2 0" rpy="0 0 1.5707963267948966" base="fixed"/>
  <robot name="right" urdf="two_link_arm.urdf" xyz="-1 0 0" base="free"/>
  <object name="red_box" shape="box" size="0.1 0.2 0.3" xyz="0 0 1" mass="0.6" color="1 0 0" mu="0.5" bounce="0.1"/>
  <object name="ball" shape="sphere" radius="0.05" xyz="0.2 0 1" mass="0.1"/>
  <object name="can" shape="cylinder" radius="0.03" length="0.12" xyz="0.4 0 1" mass="0.2" color="0 1 0 0.5"/>
  <object name="table" shape="box" size="1 1 0.05" xyz="0 0 0.4" static="true"/>
  <plugins>
    <plugin name="logger" instance="log1" rate="100" library="lib/liblogger.so">
      <param name="ports" value="/physics/poses"/>
    </plugin>
    <plugin name="logger"/>
  </plugins>
</world>
