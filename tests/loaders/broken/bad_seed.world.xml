<!-- expect: bad_seed.world.xml:2: seed="-3" is not a whole number -->
<world name="w" seed="-3">
</world>
