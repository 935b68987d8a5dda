<!-- expect: wrong_root.urdf:2: the root element is <model>, expected <robot> -->
<model name="not_a_urdf">
  <link name="a"/>
</model>
