<parts robot="eyes">
  <part name="head">
    <motor name="eyes_version" lower="-0.5" upper="0.5">
      <drive joint="l_eye_yaw" gain="1"/><drive joint="r_eye_yaw" gain="1"/>
    </motor>
    <motor name="eyes_vergence" lower="0" upper="0.9">
      <drive joint="l_eye_yaw" gain="0.5"/><drive joint="r_eye_yaw" gain="-0.5"/>
    </motor>
  </part>
  <sensor name="left_eye" type="camera" link="l_eye"/>
</parts>
