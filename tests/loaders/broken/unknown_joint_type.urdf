<!-- expect: unknown_joint_type.urdf:5: joint 'neck' has unknown type 'ball' -->
<robot name="r">
  <link name="torso"/>
  <link name="head"/>
  <joint name="neck" type="ball">
    <parent link="torso"/><child link="head"/>
  </joint>
</robot>
