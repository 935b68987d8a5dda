<!-- expect: nan_gravity.world.xml:2: gravity='0 0 nan': 'nan' is not a finite number -->
<world name="w" gravity="0 0 nan">
</world>
