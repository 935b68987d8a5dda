<!-- The teacher-learner experiment of thesis chapter 4 (section 4.1, Figures 10, 11, 18, 19):
     two ten-joint robots face each other, 4.4 m apart so that their outstretched arms (1.6 m from the shoulder) never meet. The teacher demonstrates the actions of simulations
     4-5 one by one, saying each action's CVC word; the learner forms NMFT concept-models of
     posture + word, then, shown each action again without the word, names it and imitates it.
     The teacher reports the imitation error (metrics.teacher.imitation_max_error_deg) and the
     share named right (metrics.teacher.named_fraction); the learner its NMFT figures.
       cubsim run worlds/teacher_learner.world.xml --report r.json
     For a quick run, set teacher.actions=16 on the command line (cubsim run WORLD, then the option set with teacher.actions=16).
     The robots are bolted to the world (base="fixed") and there is no ground, so that the arms
     can hang straight down past the wheels (an arm is longer than the shoulders are high). -->
<world name="teacher_learner" seed="1" gravity="0 0 -9.81" ground="false" duration="600">
  <physics plugin="physics_ode" step="0.005" solver="full" initial_mode="position"/>
  <light position="0 -4 6" color="1 1 1"/>
  <robot name="teacher" urdf="../robots/teacher_learner_robot.urdf" xyz="2.2 0 0.25"
         rpy="0 0 3.14159265358979" base="fixed"/>
  <robot name="learner" urdf="../robots/teacher_learner_robot.urdf" xyz="-2.2 0 0.25"
         rpy="0 0 0" base="fixed"/>
  <plugins>
    <plugin name="nmft_imitation" instance="teacher">
      <param name="role" value="teacher"/>
    </plugin>
    <plugin name="nmft_imitation" instance="learner">
      <param name="role" value="learner"/>
    </plugin>
  </plugins>
</world>
