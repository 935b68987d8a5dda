# The shipped model (models/grasping_right.model), without exploration, at the evaluation's
# centre position: the cube, the ball and the teddy bear (lying across the palm) stay 250 ticks,
# the cube and the ball also while the arm moves at 30 deg/s, and every release lets go (the
# object falls out of the hand). The full evaluation (ten positions, docs/grasping.md) measured
# the success rates given there.
include(${CMAKE_CURRENT_LIST_DIR}/run_grasping.cmake)
run_grasping_world(grasping_eval.world.xml --set "grasping_eval.objects=cube ball teddy"
                   --set grasping_eval.repeats=1 --set "grasping_eval.offsets=0 0")
string(JSON trained GET ${report} metrics grasping_eval attempts_trained)
expect_at_least("attempts_trained" ${trained} 1)
foreach(object cube ball teddy)
  string(JSON release GET ${report} metrics grasping_eval ${object} release_rate)
  expect_at_least("${object} release_rate" ${release} 1)
endforeach()
# attempts.csv: attempt,object,position,on_table,held_steps,reward,grabbed,touching,pushed_m,
# carried,...
file(STRINGS ${OUT}/attempts.csv rows REGEX "^[0-9]+,")
set(held 0)
set(cube_and_ball_carried 0)
foreach(row IN LISTS rows)
  string(REPLACE "," ";" cells "${row}")
  list(GET cells 1 object)
  list(GET cells 6 grabbed)
  list(GET cells 9 carry)
  math(EXPR held "${held} + ${grabbed}")
  if(NOT object STREQUAL "teddy")
    math(EXPR cube_and_ball_carried "${cube_and_ball_carried} + ${carry}")
  endif()
endforeach()
list(LENGTH rows attempts)
if(NOT attempts EQUAL 3)
  message(FATAL_ERROR "the evaluation logged ${attempts} attempts, not 3")
endif()
expect_at_least("grasps held of 3" ${held} 3)
expect_at_least("cube and ball grasps carried of 2" ${cube_and_ball_carried} 2)
foreach(file attempts.csv reward_per_attempt.png objects_used_grabbed_lost.png)
  if(NOT EXISTS ${OUT}/${file})
    message(FATAL_ERROR "the evaluation wrote no ${file} into ${OUT}")
  endif()
endforeach()
