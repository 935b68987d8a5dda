<!-- A box under a gravity so strong that it passes the blow-up threshold in the first step. -->
<world name="blow_up" seed="1" gravity="0 0 -1e6" ground="false">
  <physics plugin="physics_ode" step="0.001" max_speed="100"/>
  <object name="rocket" shape="box" size="0.1 0.1 0.1" xyz="0 0 0.5" mass="1"/>
</world>
