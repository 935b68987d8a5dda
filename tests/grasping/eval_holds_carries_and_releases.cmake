# The shipped model (models/grasping_right.model), without exploration, holds the cube, the ball
# and the teddy bear for 250 ticks at two of the evaluation's positions, keeps them while the arm
# moves at 30 deg/s and lets go on `release` (the object falls out of the hand). The full
# evaluation (ten positions, docs/grasping.md) measures 0.9 or more on each; here at least five
# of the six grasps must hold and carry, and every release must let go.
include(${CMAKE_CURRENT_LIST_DIR}/run_grasping.cmake)
run_grasping_world(grasping_eval.world.xml --set "grasping_eval.objects=cube ball teddy"
                   --set grasping_eval.repeats=1 --set "grasping_eval.offsets=0 0 0.005 0")
string(JSON trained GET ${report} metrics grasping_eval attempts_trained)
expect_at_least("attempts_trained" ${trained} 1)
foreach(object cube ball teddy)
  string(JSON release GET ${report} metrics grasping_eval ${object} release_rate)
  expect_at_least("${object} release_rate" ${release} 1)
endforeach()
# attempts.csv: attempt,object,position,held_steps,reward,grabbed,touching,pushed_m,carried,...
file(STRINGS ${OUT}/attempts.csv rows REGEX "^[0-9]+,")
set(held 0)
set(carried 0)
foreach(row IN LISTS rows)
  string(REPLACE "," ";" cells "${row}")
  list(GET cells 5 grabbed)
  list(GET cells 8 carry)
  math(EXPR held "${held} + ${grabbed}")
  math(EXPR carried "${carried} + ${carry}")
endforeach()
list(LENGTH rows attempts)
if(NOT attempts EQUAL 6)
  message(FATAL_ERROR "the evaluation logged ${attempts} attempts, not 6")
endif()
expect_at_least("grasps held of 6" ${held} 5)
expect_at_least("grasps carried of 6" ${carried} 5)
foreach(file attempts.csv reward_per_attempt.png objects_used_grabbed_lost.png)
  if(NOT EXISTS ${OUT}/${file})
    message(FATAL_ERROR "the evaluation wrote no ${file} into ${OUT}")
  endif()
endforeach()
