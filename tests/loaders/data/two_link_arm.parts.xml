<parts robot="arm">
  <part name="arm">
    <motor name="shoulder_pitch" joint="shoulder"/>
    <motor name="elbow_roll" joint="elbow"/>
  </part>
  <sensor name="tip_touch" type="touch" link="forearm" xyz="0.2 0 0" rpy="0 0 0"/>
</parts>
