<!-- expect: negative_mass.urdf:5: link 'arm' has a negative mass -->
<world name="w">
  <robot name="bot" urdf="negative_mass.urdf"/>
</world>
