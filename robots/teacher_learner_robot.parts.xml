<!-- Parts of the teacher-learner robot: its two arms, and a touch sensor on each lower arm
     (thesis Table 4). -->
<parts robot="teacher_learner_robot">
  <part name="left_arm">
    <motor name="left_shoulder" joint="left_shoulder"/>
    <motor name="left_upper_arm" joint="left_upper_arm"/>
    <motor name="left_elbow" joint="left_elbow"/>
  </part>
  <part name="right_arm">
    <motor name="right_shoulder" joint="right_shoulder"/>
    <motor name="right_upper_arm" joint="right_upper_arm"/>
    <motor name="right_elbow" joint="right_elbow"/>
  </part>
  <sensor name="left_touch" type="touch" link="left_lower_arm_link" xyz="0.375 0 0" rpy="0 0 0"/>
  <sensor name="right_touch" type="touch" link="right_lower_arm_link" xyz="0.375 0 0" rpy="0 0 0"/>
</parts>
